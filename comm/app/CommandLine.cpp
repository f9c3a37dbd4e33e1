#include "comm/app/CommandLine.hpp"

#include "comm/app/VersionText.hpp"

namespace csm::app {
namespace {

constexpr const char* kDescription =
    "csm: cross-scale FEM x DEM solver for cemented granular materials.\n"
    "A plane-strain Q8 finite-element model of a specimen whose constitutive law at every Gauss\n"
    "point is a 2D discrete-element volume element of bonded disks (DESIGN.md). Run it under\n"
    "mpirun: rank 0 solves the FEM, the other ranks integrate the volume elements.";

constexpr const char* kFooter =
    "Exit status: 0 success, 1 the run failed, 2 bad input (nothing computed or written).\n"
    "Scene keys: docs/scene-reference.md.\n\n"
    "Example:\n"
    "  csm check config/scenes/fbs02-compression.yaml --set contact.friction=0.4\n"
    "  mpirun -np 4 csm run config/scenes/fbs02-compression.yaml --out out/fbs02";

/// The scene argument and the --set overrides every subcommand takes.
void add_scene(CLI::App& command, SceneOptions& scene) {
  command.add_option("SCENE", scene.scene_file, "scene file (YAML)")->required();
  command
      .add_option("--set", scene.overrides,
                  "override a scene key, key.path=value (YAML value), repeatable")
      ->allow_extra_args(false);
}

void add_check(CLI::App& app, CheckOptions& options) {
  CLI::App* check = app.add_subcommand(
      "check", "validate a scene and print it fully resolved (defaults filled) as YAML");
  add_scene(*check, options.scene);
}

void add_run(CLI::App& app, RunOptions& options) {
  CLI::App* run = app.add_subcommand("run", "run the biaxial test of a scene");
  add_scene(*run, options.scene);
  run->add_option("--out", options.out_dir, "output folder (default out/<scene name>)");
  run->add_option("--restart", options.restart, "continue from this checkpoint (HDF5)");
}

void add_prepare(CLI::App& app, PrepareOptions& options) {
  CLI::App* prepare = app.add_subcommand(
      "prepare", "prepare (compact and bond) the scene's volume element and save it");
  add_scene(*prepare, options.scene);
  prepare->add_option("--out", options.out_file, "the prepared VE file to write (HDF5)")
      ->required();
}

void add_ve(CLI::App& app, VeOptions& options) {
  CLI::App* ve = app.add_subcommand(
      "ve",
      "drive one volume element along a deformation path (from the scene: its packing 0 "
      "at loading.confining_pressure, consolidated from preparation.pressure as in csm run)");
  add_scene(*ve, options.scene);
  ve->add_option("--path", options.path_csv,
                 "CSV path, header F11,F12,F21,F22 (any component may be a stress target s11..)")
      ->required();
  ve->add_option("--out", options.out_dir, "output folder, receives ve.csv")->required();
  CLI::Option* prepared = ve->add_option("--ve", options.ve_file, "prepared VE (csm prepare)");
  CLI::Option* packing =
      ve->add_option("--packing", options.packing_csv, "packing CSV used as given (x,y,r)");
  prepared->excludes(packing);
  ve->add_flag("--bond-touching", options.bond_touching,
               "with --packing: bond every pair whose gap is below 1e-6 <a>")
      ->needs(packing);
  ve->add_flag("--tangent", options.tangent,
               "also write tangent.csv: A = dP/dF of the scene's tangent.kind at every row");
}

}  // namespace

void describe_command_line(CLI::App& app, Invocation& invocation) {
  app.description(kDescription);
  app.footer(kFooter);
  app.set_version_flag(
      "--version", [] { return version_text(); },
      "print csm's version and its libraries' versions, then exit");
  app.require_subcommand(1);
  add_run(app, invocation.run);
  add_check(app, invocation.check);
  add_prepare(app, invocation.prepare);
  add_ve(app, invocation.ve);
}

int dispatch(const CLI::App& app, Invocation& invocation) {
  if (app.got_subcommand("check")) return check_command(invocation.check);
  if (app.got_subcommand("run")) return run_command(invocation.run);
  if (app.got_subcommand("prepare")) return prepare_command(invocation.prepare);
  return ve_command(invocation.ve);
}

}  // namespace csm::app
