#include "comm/ResponseRecord.hpp"

#include <charconv>
#include <stdexcept>

namespace csm::comm {

namespace {
constexpr std::size_t kHead = 2;    // status, has_tangent
constexpr std::size_t kStress = 8;  // cauchy, piola (row-major)
constexpr std::size_t kStats = 14;
constexpr std::size_t kTangent = 16;

void pack_tensor(const macro::Tensor2& t, double* out) {
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) out[2 * i + j] = t(i, j);
}

void unpack_tensor(const double* in, macro::Tensor2& t) {
  for (int i = 0; i < 2; ++i)
    for (int j = 0; j < 2; ++j) t(i, j) = in[2 * i + j];
}
}  // namespace

std::size_t record_length(bool want_tangent) {
  return kHead + kStress + kStats + (want_tangent ? kTangent : 0);
}

void pack_response(const macro::PointResponse& response, PointStatus status, bool want_tangent,
                   double* record) {
  record[0] = static_cast<double>(status);
  record[1] = response.has_tangent ? 1.0 : 0.0;
  pack_tensor(response.cauchy, record + kHead);
  pack_tensor(response.piola, record + kHead + 4);
  // Integer statistics stay exact as doubles up to 2^53 steps or bonds.
  const macro::MicroStatistics& s = response.stats;
  double* stats = record + kHead + kStress;
  stats[0] = s.void_ratio;
  stats[1] = s.coordination;
  stats[2] = s.cohesive_coordination;
  stats[3] = static_cast<double>(s.broken_bonds);
  stats[4] = s.unbalanced_force_ratio;
  stats[5] = static_cast<double>(s.dem_steps);
  stats[6] = s.converged ? 1.0 : 0.0;
  stats[7] = s.wall_s;
  stats[8] = static_cast<double>(s.implicit_iterations);
  stats[9] = s.implicit ? 1.0 : 0.0;
  stats[10] = s.fallback ? 1.0 : 0.0;
  stats[11] = s.avalanche ? 1.0 : 0.0;
  stats[12] = s.largest_rupture_index;
  stats[13] = s.kinetic_energy_density;
  if (!want_tangent) return;
  double* tangent = stats + kStats;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) tangent[4 * r + c] = response.tangent(r, c);
}

PointStatus unpack_response(const double* record, bool want_tangent,
                            macro::PointResponse& response) {
  const auto status = static_cast<PointStatus>(static_cast<int>(record[0]));
  response.ok = status == PointStatus::ok;
  response.has_tangent = want_tangent && record[1] != 0.0;
  unpack_tensor(record + kHead, response.cauchy);
  unpack_tensor(record + kHead + 4, response.piola);
  const double* stats = record + kHead + kStress;
  macro::MicroStatistics& s = response.stats;
  s.void_ratio = stats[0];
  s.coordination = stats[1];
  s.cohesive_coordination = stats[2];
  s.broken_bonds = static_cast<std::int64_t>(stats[3]);
  s.unbalanced_force_ratio = stats[4];
  s.dem_steps = static_cast<std::int64_t>(stats[5]);
  s.converged = stats[6] != 0.0;
  s.wall_s = stats[7];
  s.implicit_iterations = static_cast<std::int64_t>(stats[8]);
  s.implicit = stats[9] != 0.0;
  s.fallback = stats[10] != 0.0;
  s.avalanche = stats[11] != 0.0;
  s.largest_rupture_index = stats[12];
  s.kinetic_energy_density = stats[13];
  response.tangent.setZero();
  if (response.has_tangent) {
    const double* tangent = stats + kStats;
    for (int r = 0; r < 4; ++r)
      for (int c = 0; c < 4; ++c) response.tangent(r, c) = tangent[4 * r + c];
  }
  response.failure.clear();
  return status;
}

std::string pack_reasons(const ReasonList& reasons) {
  // Each entry: gp, byte length, then the text: "gp len text".
  std::string bytes;
  for (const auto& [gp, text] : reasons)
    bytes += std::to_string(gp) + ' ' + std::to_string(text.size()) + ' ' + text;
  return bytes;
}

ReasonList unpack_reasons(const std::string& bytes) {
  ReasonList reasons;
  const char* pos = bytes.data();
  const char* end = bytes.data() + bytes.size();
  auto number = [&]() {
    std::size_t value = 0;
    const auto [next, error] = std::from_chars(pos, end, value);
    if (error != std::errc() || next == end)
      throw std::runtime_error("corrupt failure-reason message");
    pos = next + 1;
    return value;
  };
  while (pos < end) {
    const std::size_t gp = number();
    const std::size_t length = number();
    if (length > static_cast<std::size_t>(end - pos))
      throw std::runtime_error("corrupt failure-reason message");
    reasons.emplace_back(gp, std::string(pos, length));
    pos += length;
  }
  return reasons;
}

}  // namespace csm::comm
