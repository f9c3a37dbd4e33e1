#pragma once
/// The csm subcommands: one options struct and one function per subcommand, called by Main.cpp.
///
/// Each function returns the process exit status (ExitStatus). The options structs hold exactly
/// what the command line gave (DESIGN.md "Command line"); CommandLine.cpp fills them with CLI11.
#include "config/Scene.hpp"

#include <string>
#include <vector>

namespace csm::app {

/// Exit statuses of csm, the same on every rank.
enum ExitStatus : int {
  kSuccess = 0,
  kRunFailed = 1,  ///< the computation started but could not finish (e.g. below the minimum step)
  kBadInput = 2,   ///< bad command line, scene or input file: nothing was computed or written
};

/// The scene every subcommand starts from, and its `--set key.path=value` overrides.
struct SceneOptions {
  std::string scene_file;
  std::vector<std::string> overrides;
};

/// `csm check SCENE [--set ...]`
struct CheckOptions {
  SceneOptions scene;
};

/// `csm run SCENE [--out DIR] [--set ...] [--restart CKPT.h5]`
struct RunOptions {
  SceneOptions scene;
  std::string out_dir;  ///< "" until resolved: then out/<scene name>
  std::string restart;  ///< checkpoint to continue from, "" = start afresh
};

/// `csm prepare SCENE --out VE.h5 [--set ...]`
struct PrepareOptions {
  SceneOptions scene;
  std::string out_file;
};

/// `csm ve SCENE --path PATH.csv --out DIR [--ve VE.h5 | --packing PACK.csv [--bond-touching]]`
struct VeOptions {
  SceneOptions scene;
  std::string path_csv;        ///< the F / stress path, one row per increment
  std::string out_dir;         ///< receives ve.csv
  std::string ve_file;         ///< a prepared VE (csm prepare output), "" = from the scene
  std::string packing_csv;     ///< a packing used as given, "" = from the scene
  bool bond_touching = false;  ///< with --packing: bond every pair closer than 1e-6 <a>
  bool tangent = false;        ///< also write tangent.csv: A = ∂P/∂F of tangent.kind per row
};

int check_command(const CheckOptions& options);
int run_command(RunOptions options);
/// `csm run` of a scene already loaded (the Python module's in-process run): the same checks,
/// errors reported and exit status as run_command.
int run_loaded_scene(RunOptions options, const config::Scene& scene);
int prepare_command(const PrepareOptions& options);
int ve_command(const VeOptions& options);

}  // namespace csm::app
