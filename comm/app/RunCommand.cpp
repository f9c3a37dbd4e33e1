// csm run: the biaxial test of a specimen whose Gauss points are DEM volume elements.
//
// Every rank builds the farm; rank 0 then runs the macro solve (PETSc on PETSC_COMM_SELF) and
// writes every output, the other ranks serve their VEs until rank 0 stops them. Errors that
// every rank sees alike (a bad checkpoint) return kBadInput everywhere; an error on one rank
// while the others may be waiting in a collective call aborts the MPI job with the message, so
// a run never hangs.
#include "comm/app/CheckpointOutput.hpp"
#include "comm/app/Commands.hpp"
#include "comm/app/Console.hpp"
#include "comm/app/FieldOutput.hpp"
#include "comm/app/InputChecks.hpp"
#include "comm/app/MacroCheckpoint.hpp"
#include "comm/app/OutputFolder.hpp"
#include "comm/app/RestartChecks.hpp"
#include "comm/app/SceneModels.hpp"
#include "comm/app/SceneVolumes.hpp"
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"
#include "csm/Version.hpp"
#include "macro/BiaxialTest.hpp"
#include "macro/CurveCsvWriter.hpp"
#include "macro/ExplicitDynamics.hpp"
#include "macro/PetscCheck.hpp"
#include "macro/ProgressLine.hpp"

#include <mpi.h>
#include <petscsys.h>

#include <fstream>
#include <iostream>
#include <memory>

namespace csm::app {
namespace {

namespace fs = std::filesystem;

/// Where a restarted run resumes: the macro state and the reader of the committed VE states.
struct RestartPoint {
  std::unique_ptr<comm::CheckpointReader> reader;
  macro::MacroState state;
};

/// Refuses a checkpoint of another specimen, loading or material than the scene's, or of
/// another scheme or platen programme (a settled run's checkpoint is at rest on a row, a moving
/// run's on its ramp); the other numerical settings, final strain and outputs may change.
void check_restart_scene(const std::string& path, const config::Scene& written,
                         const config::Scene& scene) {
  const bool same = written.specimen == scene.specimen &&
                    written.loading.test == scene.loading.test &&
                    written.loading.platen == scene.loading.platen &&
                    written.loading.confining_pressure == scene.loading.confining_pressure &&
                    written.localisation == scene.localisation && same_packings(written, scene) &&
                    written.solver.scheme == scene.solver.scheme &&
                    written.solver.settle_rows == scene.solver.settle_rows &&
                    written.solver.mesh_mass_scale == scene.solver.mesh_mass_scale;
  if (!same)
    throw comm::CheckpointError(
        "checkpoint " + path +
        " was written for another specimen, loading, material, solver.scheme, "
        "solver.settle_rows or solver.mesh_mass_scale than this scene's (compare its /scene with "
        "the scene)");
}

/// Collective on every rank; throws comm::CheckpointError alike on every rank.
RestartPoint open_restart(const std::string& path, const config::Scene& scene, std::size_t n_gp) {
  RestartPoint r;
  r.reader = std::make_unique<comm::CheckpointReader>(MPI_COMM_WORLD, path, n_gp);
  config::Scene written;
  try {
    written = config::load_scene_text(r.reader->header().scene);
  } catch (const config::SceneError& e) {
    throw comm::CheckpointError("checkpoint " + path + ": its scene does not load: " + e.what());
  }
  check_restart_scene(path, written, scene);
  std::string warning;
  try {
    r.state = from_macro_section(r.reader->macro(), &warning);
    check_macro_state(r.state, mesh_dofs(scene.specimen));
    check_platen(r.state, scene);
  } catch (const comm::CheckpointError& e) {
    throw comm::CheckpointError("checkpoint " + path + ": " + e.what());
  }
  if (!warning.empty()) report_error("run", "warning: " + warning);
  return r;
}

/// PETSc for the macro solve of rank 0 alone.
class PetscSession {
 public:
  PetscSession() {
    PETSC_COMM_WORLD = MPI_COMM_SELF;
    macro::petsc_check(PetscInitializeNoArguments(), "PetscInitializeNoArguments");
  }
  ~PetscSession() { PetscFinalize(); }
  PetscSession(const PetscSession&) = delete;
  PetscSession& operator=(const PetscSession&) = delete;
};

/// Rank 0: the load stepping with every output attached. Returns the exit status.
int run_master(comm::MpiFarm<VePoint>& farm, const config::Scene& scene, const fs::path& out,
               const std::optional<macro::MacroState>& start, std::ostream& log) {
  PetscSession petsc;
  macro::BiaxialTest test(biaxial_settings(scene), load_stepping(scene), path_following(scene));
  const int start_step = start ? start->step : 0;
  const bool explicit_scheme = scene.solver.scheme == config::MacroScheme::explicit_dynamics;
  macro::CurveCsvWriter curve((out / "curve.csv").string(),
                              start ? start->curve : std::vector<macro::CurveRow>{},
                              explicit_scheme);
  macro::ProgressReporter screen(std::cout, scene.loading.final_axial_strain);
  macro::ProgressReporter logged(log, scene.loading.final_axial_strain, true);
  CheckpointOutput checkpoints(farm, out, scene.checkpoint.every,
                               {config::to_yaml(scene), kGitHash}, start_step);
  std::vector<macro::BiaxialObserver*> observers{&curve, &screen, &logged, &checkpoints};
  std::optional<FieldOutput> fields;
  if (scene.output.fields_every > 0) {
    const output::LoadingView loading{std::string(config::name_of(scene.loading.test)),
                                      std::string(config::name_of(scene.loading.platen)),
                                      scene.loading.confining_pressure};
    fields.emplace(out, test.mesh(), loading, scene.output.fields_every, scene.output.vtk,
                   start ? std::int64_t{start_step} : std::int64_t{-1});
    observers.insert(observers.begin() + 1, &*fields);
  }
  macro::ObserverList all(observers);
  macro::RunStatus status;
  try {
    if (explicit_scheme)
      status = macro::ExplicitDynamics(test, explicit_settings(scene)).run(farm, all, start);
    else
      status = test.run(farm, all, start);
  } catch (const comm::MpiError&) {
    throw;  // the ranks may not answer: no collective write
  } catch (const comm::CheckpointError&) {
    throw;  // the checkpoint itself failed: another attempt would fail alike
  } catch (const macro::TimeStepError&) {
    throw;  // bad input, before any step
  } catch (const std::exception& e) {
    // The ranks are alive (a VE threw, a solve failed): keep the last committed step. An
    // explicit run's VEs have moved on from its last row: its last checkpoint is the one.
    if (explicit_scheme) throw;
    throw std::runtime_error(std::string(e.what()) + "; " + checkpoints.save_after_failure());
  }
  farm.stop();
  if (status.outcome == macro::RunOutcome::completed) return kSuccess;
  report_error("run", status.message + " (restart from the last checkpoint in " + out.string() +
                          " with other settings)");
  return kRunFailed;
}

int run_on_every_rank(const RunOptions& options, const config::Scene& scene) {
  const std::size_t n_gp = 4 * std::size_t(scene.specimen.nx) * std::size_t(scene.specimen.ny);
  std::optional<RestartPoint> restart;
  if (!options.restart.empty()) restart = open_restart(options.restart, scene, n_gp);
  const int start_step = restart ? restart->state.step : -1;

  const fs::path out = options.out_dir;
  std::ofstream log;
  comm::FarmSettings settings = farm_settings(scene);
  if (is_root()) settings.log = &log;

  // A restart takes every VE from the checkpoint: the scene's packings (and its cache file)
  // are needed only for a fresh run.
  std::optional<SceneVolumes> volumes;
  if (!restart) volumes.emplace(scene);
  const auto make = [&](std::size_t gp) {
    return restart ? restored_point(*restart->reader, options.restart, gp, scene)
                   : volumes->point(gp);
  };
  comm::MpiFarm<VePoint> farm(MPI_COMM_WORLD, n_gp, make, settings);
  std::optional<macro::MacroState> start;
  if (restart) {
    start = restart->state;
    restart->reader.reset();  // collective close, on every rank
  }
  // Only now, every input read and every VE made: a refused file leaves the folder untouched.
  if (is_root()) {
    prepare_output_folder(out, start_step);
    log.open(out / "log.txt", std::ios::app);
  }
  if (!farm.is_master()) {
    farm.serve();
    return kSuccess;
  }
  try {
    return run_master(farm, scene, out, start, log);
  } catch (const macro::TimeStepError& e) {
    farm.stop();
    report_error("run", e.what());
    log << "csm run: " << e.what() << std::endl;
    return kBadInput;
  } catch (const std::exception& e) {
    farm.stop();  // the workers leave serve(); nobody is left waiting
    report_error("run", e.what());
    log << "csm run: " << e.what() << std::endl;
    return kRunFailed;
  }
}

}  // namespace

int run_command(RunOptions options) {
  const auto scene = load_scene(options.scene, "run");
  return scene ? run_loaded_scene(std::move(options), *scene) : kBadInput;
}

int run_loaded_scene(RunOptions options, const config::Scene& scene) {
  if (!check_run_inputs(options, scene)) return kBadInput;
  try {
    return run_on_every_rank(options, scene);
  } catch (const comm::CheckpointError& e) {
    report_error("run", e.what());
    return kBadInput;
  } catch (const CacheMismatch& e) {
    report_error("run", e.what());
    return kBadInput;
  } catch (const std::exception& e) {
    report_error_any_rank("run", e.what());
    abort_if_parallel(kRunFailed);
    return kRunFailed;
  }
}

}  // namespace csm::app
