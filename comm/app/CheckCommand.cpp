// csm check: validate a scene and print it fully resolved, as YAML that csm check accepts again.
#include "comm/app/Commands.hpp"
#include "comm/app/Console.hpp"
#include "comm/app/InputChecks.hpp"
#include "config/SceneFile.hpp"

namespace csm::app {

int check_command(const CheckOptions& options) {
  const auto scene = load_scene(options.scene, "check");
  if (!scene) return kBadInput;
  print_root(config::to_yaml(*scene));
  return kSuccess;
}

}  // namespace csm::app
