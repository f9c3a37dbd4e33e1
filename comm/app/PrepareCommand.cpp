// csm prepare: prepare every packing of a scene and save them as one file of VE states, the
// layout of a checkpoint's points (comm/Checkpoint.hpp). The file is the scene's
// `preparation.cache` for csm run and the `--ve` input of csm ve.
//
// Rank 0 does all the work: a preparation is deterministic, so another rank would only repeat
// it. The other ranks return at once with success (Main.cpp reduces the statuses).
#include "comm/Checkpoint.hpp"
#include "comm/app/Commands.hpp"
#include "comm/app/Console.hpp"
#include "comm/app/InputChecks.hpp"
#include "comm/app/SceneModels.hpp"
#include "comm/app/SceneVolumes.hpp"
#include "config/SceneFile.hpp"
#include "csm/Version.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

namespace csm::app {
namespace {

/// One line of what packing k reached: seed, Z, e, the mean pressure (σ0 reached), bonds, the
/// DEM steps of its history (compaction kept and relaxation) and the wall time.
std::string prepared_line(std::size_t k, const config::Scene& scene, micro::VolumeElement ve,
                          const micro::ContactParameters& contact, double wall_s) {
  const micro::VeResponse r = micro::measure(ve, contact);
  const double pressure = -0.5 * (r.cauchy(0, 0) + r.cauchy(1, 1));
  char line[256];
  std::snprintf(line, sizeof line,
                "packing %zu: seed %lld, Z = %.4f, e = %.4f, sigma0 = %.6g Pa, %lld bonds, "
                "%lld DEM steps, %.2f s\n",
                k, static_cast<long long>(scene.grains.seed) + static_cast<long long>(k),
                ve.coordination(), ve.void_ratio(), pressure,
                static_cast<long long>(ve.bonded_count()), static_cast<long long>(ve.steps),
                wall_s);
  return line;
}

/// Rank 0: prepares the packings one after the other, then writes them all.
int prepare_and_write(const PrepareOptions& options, config::Scene scene) {
  scene.preparation.cache.clear();  // csm prepare always prepares afresh
  SceneVolumes volumes(scene);
  const micro::ContactParameters contact = contact_parameters(scene);
  std::vector<micro::FlatState> flats;
  for (std::size_t k = 0; k < volumes.packing_count(); ++k) {
    const auto start = std::chrono::steady_clock::now();
    const micro::VolumeElement& ve = volumes.packing(k);
    const std::chrono::duration<double> wall = std::chrono::steady_clock::now() - start;
    print_root(prepared_line(k, scene, ve, contact, wall.count()));
    flats.push_back(
        micro::VolumePoint(ve, contact, dynamics_settings(scene), tangent_settings(scene))
            .flatten());
  }
  comm::LocalStates states;
  for (std::size_t k = 0; k < flats.size(); ++k) states.emplace_back(k, &flats[k]);
  comm::write_checkpoint(MPI_COMM_SELF, options.out_file, {config::to_yaml(scene), kGitHash},
                         comm::MacroSection{}, flats.size(), states);
  print_root("wrote " + std::to_string(flats.size()) + " prepared VE(s) to " + options.out_file +
             "\n");
  return kSuccess;
}

}  // namespace

int prepare_command(const PrepareOptions& options) {
  const auto scene = load_scene(options.scene, "prepare");
  if (!scene || !check_prepare_inputs(options)) return kBadInput;
  if (!is_root()) return kSuccess;
  try {
    return prepare_and_write(options, *scene);
  } catch (const std::exception& e) {
    report_error("prepare", e.what());
    return kRunFailed;
  }
}

}  // namespace csm::app
