// csm's DEM step timed on the prepared 400-grain VE, and the same VE handed to LAMMPS: writes
// the packing as a LAMMPS data file and the shared constants (stiffness, friction, time step,
// skin, strain rate, step count) as a LAMMPS include file, so gran2d-ve400.in runs the same
// disks, cell, contact stiffness, time step and loading as the csm loop timed here.
//
// The packing is the paper's 400-grain random packing (seed 1) compacted to σ0 = 7 MPa at a
// compaction friction of 0.1 without rolling resistance: Z ≈ 3.66, a packing that stands without
// bonds and without its preparation's tangential springs. (Looser packings fall apart: the paper
// VE, Z = 3.05 with rolling resistance, goes to Z = 0.01 in csm within 2·10⁴ steps once debonded; a
// Z = 3.05 packing compacted at μ = 0.5 goes to Z = 0.45 in LAMMPS, whose contact springs start at
// zero, within 5·10⁴ steps.) Both sides run the same slow pure shear of the cell (x shortening, y
// lengthening) from rest. csm is timed twice on it: frictional (bonds removed, no rolling: LAMMPS's
// physics) and bonded with the paper's rolling resistance (csm's real workload, every contact
// bonded at the end of the preparation).
#include "LammpsDataFile.hpp"
#include "PreparedVe.hpp"
#include "micro/ContactForces.hpp"
#include "micro/DemStepper.hpp"
#include "micro/QuasiStaticDriver.hpp"

#include <CLI/CLI.hpp>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <ostream>
#include <stdexcept>
#include <string>

namespace {

using csm::micro::ContactParameters;
using csm::micro::VolumeElement;

/// What the command line sets.
struct Options {
  std::string out;
  long steps = 50000;
  double strain_per_step = 1e-8;     ///< ε̇·dt: 5e-4 of pure shear over the default steps
  int repeats = 3;                   ///< the fastest of this many timed runs is reported
  double normal_damping = 0.3;       ///< LAMMPS's normal dashpot, fraction of critical (see .in)
  double compaction_friction = 0.1;  ///< of the shared packing's preparation
};

/// One timed run: wall and CPU time (the CPU time is what a shared, loaded machine leaves
/// comparable) and the coordination at its end.
struct Timing {
  double seconds = 0.0;
  double cpu_seconds = 0.0;
  double coordination = 0.0;
};

/// The VE as LAMMPS sees it: no bonds, and the contact law without rolling resistance.
VolumeElement without_bonds(VolumeElement ve) {
  std::fill(ve.contacts.bonded.begin(), ve.contacts.bonded.end(), std::uint8_t{0});
  return ve;
}

ContactParameters without_rolling(ContactParameters p) {
  p.kr = 0.0;
  p.lr = 0.0;
  return p;
}

/// Gear steps of pure shear from the VE's state; the VE is copied, so every repeat starts alike.
Timing time_steps(VolumeElement ve, const ContactParameters& contact, const Options& o) {
  csm::micro::DynamicsSettings s;  // Gear, α = 0.1, local damping 0.7, no viscous damping
  csm::micro::ContactForces forces(ve, contact, s.viscous_damping);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  const double dt_unit = csm::micro::time_step(ve, contact, 1.0);
  csm::micro::DemStepper stepper(ve, s, s.time_step_factor * dt_unit, dt_unit);
  const Eigen::Matrix2d H_start = ve.cell;
  const auto start = std::chrono::steady_clock::now();
  const std::clock_t cpu_start = std::clock();
  for (long k = 1; k <= o.steps; ++k) {
    const double e = o.strain_per_step * static_cast<double>(k);
    stepper.step(ve, forces, Eigen::Vector2d(1.0 - e, 1.0 + e).asDiagonal() * H_start);
  }
  Timing t;
  t.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.coordination =
      2.0 * static_cast<double>(forces.contact_count()) / static_cast<double>(ve.grain_count());
  return t;
}

/// The shared packing: compacted with μ and without rolling, then bonded (preparation's end).
VolumeElement prepare_packing(const ContactParameters& frictional, double compaction_friction) {
  csm::micro::PreparationSettings preparation;  // σ0 = 7 MPa
  preparation.adjust_friction = false;
  preparation.compaction_friction = compaction_friction;
  csm::micro::PreparationReport r;
  const auto start = std::chrono::steady_clock::now();
  VolumeElement ve = csm::micro::prepare_volume_element(csm::micro::PackingSettings{}, preparation,
                                                        frictional, {}, &r);
  std::printf("prepared: Z = %.3f at compaction friction %.2f, e = %.4f, %lld DEM steps, %.2f s\n",
              r.coordination, r.compaction_friction, ve.void_ratio(),
              static_cast<long long>(r.dem_steps),
              std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
  return ve;
}

Timing fastest(const VolumeElement& ve, const ContactParameters& contact, const Options& o) {
  Timing best;
  for (int r = 0; r < o.repeats; ++r) {
    const Timing t = time_steps(ve, contact, o);
    if (r == 0 || t.cpu_seconds < best.cpu_seconds) best = t;
  }
  return best;
}

/// A human line on stdout and a row of csm.csv (variant,steps,grains,wall_s,cpu_s,coordination).
void report(const char* variant, const Timing& t, const VolumeElement& ve, const Options& o,
            std::ostream& csv) {
  const double particle_steps =
      static_cast<double>(o.steps) * static_cast<double>(ve.grain_count());
  std::printf(
      "csm %s: %ld steps x %zu grains, fastest of %d: wall %.4f s, CPU %.4f s: "
      "%.2f ns per particle-step (wall), %.2f (CPU), Z at the end %.3f\n",
      variant, o.steps, ve.grain_count(), o.repeats, t.seconds, t.cpu_seconds,
      1e9 * t.seconds / particle_steps, 1e9 * t.cpu_seconds / particle_steps, t.coordination);
  char row[256];
  std::snprintf(row, sizeof row, "%s,%ld,%zu,%.6f,%.6f,%.4f\n", variant, o.steps, ve.grain_count(),
                t.seconds, t.cpu_seconds, t.coordination);
  csv << row << std::flush;
}

/// Opens `path` for writing; refuses to replace an existing file.
std::ofstream create(const std::filesystem::path& path) {
  if (std::filesystem::exists(path))
    throw std::runtime_error(path.string() + " exists; give a fresh --out folder");
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path.string());
  return out;
}

/// LAMMPS `variable` lines with csm's constants; gran2d-ve400.in includes them.
void write_lammps_parameters(const VolumeElement& ve, const ContactParameters& contact,
                             const Options& o, std::ostream& out) {
  const csm::micro::DynamicsSettings s;
  const double dt = s.time_step_factor * csm::micro::time_step(ve, contact, 1.0);
  // Hooke's dashpot is m_eff·γn·vn: a fraction ζ of critical 2√(m_eff·kn) for the mean pair.
  const double mean_mass = ve.density * M_PI * ve.mean_radius() * ve.mean_radius();
  const double gamma_n = 2.0 * o.normal_damping * std::sqrt(contact.kn / (0.5 * mean_mass));
  char line[512];
  std::snprintf(line, sizeof line,
                "variable kn equal %.17g\nvariable kt equal %.17g\nvariable mu equal %.17g\n"
                "variable gamma_n equal %.17g\nvariable rho equal %.17g\n"
                "variable dt equal %.17g\nvariable skin equal %.17g\n"
                "variable erate equal %.17g\nvariable steps equal %ld\n",
                contact.kn, contact.kt, contact.mu, gamma_n, ve.density, dt, 0.1 * ve.mean_radius(),
                o.strain_per_step / dt, o.steps);
  out << line;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"csm's DEM step on the 400-grain VE, and that VE written for LAMMPS"};
  app.add_option("--out", o.out, "folder for ve400.data, params.in, csm.csv (must not hold them)")
      ->required();
  app.add_option("--steps", o.steps, "DEM steps per timed run")->check(CLI::PositiveNumber);
  app.add_option("--strain-per-step", o.strain_per_step, "pure-shear strain per step")
      ->check(CLI::Range(0.0, 1e-4));
  app.add_option("--repeats", o.repeats, "timed runs; the fastest is reported")
      ->check(CLI::PositiveNumber);
  app.add_option("--normal-damping", o.normal_damping,
                 "LAMMPS normal dashpot, fraction of critical")
      ->check(CLI::Range(0.0, 1.0));
  app.add_option("--compaction-friction", o.compaction_friction,
                 "friction while compacting the shared packing")
      ->check(CLI::Range(0.0, 2.0));
  CLI11_PARSE(app, argc, argv);
  try {
    const std::filesystem::path out(o.out);
    std::filesystem::create_directories(out);
    const ContactParameters contact = csm::bench::paper_contacts();
    const ContactParameters frictional_contact = without_rolling(contact);
    const VolumeElement ve = prepare_packing(frictional_contact, o.compaction_friction);
    const VolumeElement frictional = without_bonds(ve);
    auto csv = create(out / "csm.csv");
    {
      auto data = create(out / "ve400.data");
      csm::bench::write_lammps_data(ve, data);
      auto parameters = create(out / "params.in");
      write_lammps_parameters(ve, frictional_contact, o, parameters);
    }
    csv << "variant,steps,grains,wall_s,cpu_s,coordination\n";
    std::printf(
        "VE: %zu grains, cell %.6g x %.6g m (off-diagonal %.3g, %.3g), Z = %.3f, "
        "dt = %.4g s\n",
        ve.grain_count(), ve.cell(0, 0), ve.cell(1, 1), ve.cell(0, 1), ve.cell(1, 0),
        ve.coordination(),
        csm::micro::DynamicsSettings{}.time_step_factor * csm::micro::time_step(ve, contact, 1.0));
    report("frictional", fastest(frictional, frictional_contact, o), frictional, o, csv);
    report("bonded+rolling", fastest(ve, contact, o), ve, o, csv);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "csm_peer_dem: %s\n", e.what());
    return 2;
  }
  return 0;
}
