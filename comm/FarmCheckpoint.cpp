#include "comm/FarmCheckpoint.hpp"

#include "comm/ArchiveBytes.hpp"

#include <string>
#include <utility>
#include <vector>

namespace csm::comm {

void write_farm_checkpoint(const FarmLayout& layout, const PointHost& points,
                           const std::filesystem::path& path, const CheckpointHeader& header,
                           const MacroSection& macro) {
  std::string name = path.string();
  broadcast_bytes(layout.comm, name, 0);
  const std::vector<std::pair<std::size_t, micro::FlatState>> flat = points.flatten();
  LocalStates states;
  states.reserve(flat.size());
  for (const auto& [gp, state] : flat) states.emplace_back(gp, &state);
  write_checkpoint(layout.comm, name, header, macro, layout.n_gp, states);
}

}  // namespace csm::comm
