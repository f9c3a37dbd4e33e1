// prepare and ve until they exist: they validate all their inputs exactly as the real
// commands will (bad input still exits 2), then say plainly that the computation is not built.
#include "comm/app/Commands.hpp"
#include "comm/app/Console.hpp"
#include "comm/app/InputChecks.hpp"

namespace csm::app {
namespace {

int not_built(const std::string& command, const std::string& what) {
  report_error(command, what + " is not built yet");
  return kNotBuilt;
}

}  // namespace

int prepare_command(const PrepareOptions& options) {
  const auto scene = load_scene(options.scene, "prepare");
  if (!scene || !check_prepare_inputs(options)) return kBadInput;
  return not_built("prepare", "the VE preparation");
}

int ve_command(const VeOptions& options) {
  const auto scene = load_scene(options.scene, "ve");
  if (!scene || !check_ve_inputs(options, *scene)) return kBadInput;
  return not_built("ve", "the VE driver");
}

}  // namespace csm::app
