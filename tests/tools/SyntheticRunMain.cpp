// csm_synthetic_run: writes fields.h5 and the ParaView files of a synthetic shear-band run, for the
// Python tools' tests (band angle recovery, VTU validation). Not a solver: the fields are analytic.
#include "comm/output/FieldsWriter.hpp"
#include "comm/output/VtuWriter.hpp"
#include "tests/tools/SyntheticRun.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>

int main(int argc, char** argv) {
  CLI::App app{"Write the output files of a synthetic run with a straight shear band"};
  std::filesystem::path out;
  csm::test::SyntheticBand band;
  int steps = 3;
  app.add_option("--out", out, "output directory (created; must not hold fields.h5)")->required();
  app.add_option("--nx", band.nx, "elements across");
  app.add_option("--ny", band.ny, "elements up");
  app.add_option("--angle", band.angle_deg, "band angle to the horizontal (deg)");
  app.add_option("--half-width", band.half_width, "band half-width w (m)");
  app.add_option("--steps", steps, "output steps (axial strain 1 % per step)");
  CLI11_PARSE(app, argc, argv);
  try {
    std::filesystem::create_directories(out);
    const csm::output::MeshView mesh = csm::test::structured_q8_mesh(band);
    csm::output::FieldsWriter fields(out / "fields.h5", mesh, csm::output::FieldsFileMode::create);
    csm::output::VtuWriter vtu(out, mesh, csm::output::FieldsFileMode::create);
    for (int step = 1; step <= steps; ++step) {
      const auto snapshot =
          csm::test::synthetic_snapshot(band, mesh, step, 0.01 * step, 0.002 * (step - 1));
      fields.write(snapshot);
      vtu.write(snapshot);
    }
  } catch (const std::exception& error) {
    std::cerr << "csm_synthetic_run: " << error.what() << '\n';
    return 1;
  }
  return 0;
}
