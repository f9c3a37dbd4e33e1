// Drained biaxial compression of one prepared 400-grain VE (σ11 = −σ3 held by the servo, F22
// imposed): prints the response as CSV on stdout and a summary (peak, residual) on stderr.
//   csm_micro_biaxial [gear|fire] [final axial strain] [increment] [force tolerance]
#include "PreparedVe.hpp"
#include "micro/MixedControl.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  using namespace csm;
  const bool fire = argc > 1 && std::string(argv[1]) == "fire";
  const double final_strain = argc > 2 ? std::atof(argv[2]) : 0.03;
  const double increment = argc > 3 ? std::atof(argv[3]) : 1e-4;
  const double sigma3 = 7.0e6;
  micro::VolumeElement ve = bench::paper_ve();
  micro::DynamicsSettings s;
  s.integrator = fire ? micro::Integrator::fire : micro::Integrator::gear;
  s.max_steps = 200000;
  if (argc > 4) s.force_tolerance = std::atof(argv[4]);
  std::vector<micro::PathRow> rows;
  const int n = static_cast<int>(std::lround(final_strain / increment));
  for (int k = 1; k <= n; ++k) {
    micro::PathRow row;
    row.stress_controlled = {true, false, false, false};
    row.value = {-sigma3, 0.0, 0.0, 1.0 - k * increment};
    rows.push_back(row);
  }
  const auto out = micro::drive_path(ve, rows, bench::paper_contacts(), s);
  std::printf(
      "axial_strain,q,p,volumetric_strain,broken_bonds,cohesive_coordination,dem_steps,"
      "converged\n");
  double peak = 0.0, peak_strain = 0.0, wall = 0.0;
  long long steps = 0;
  for (std::size_t k = 0; k < out.size(); ++k) {
    const auto& r = out[k];
    const double q = r.cauchy(0, 0) - r.cauchy(1, 1), p = -0.5 * r.cauchy.trace();
    const double strain = (k + 1) * increment;
    if (q > peak) {
      peak = q;
      peak_strain = strain;
    }
    steps += r.dem_steps;
    wall += r.wall_s;
    std::printf("%.5f,%.6g,%.6g,%.6g,%lld,%.4f,%lld,%d\n", strain, q, p,
                1.0 - r.deformation_gradient.determinant(), static_cast<long long>(r.broken_bonds),
                r.cohesive_coordination, static_cast<long long>(r.dem_steps), r.converged ? 1 : 0);
  }
  const auto& last = out.back();
  std::fprintf(stderr,
               "%s: peak q = %.2f MPa at %.2f %%, q at %.2f %% = %.2f MPa, broken bonds %lld of "
               "%lld, %lld DEM steps, %.1f s\n",
               fire ? "fire" : "gear", peak * 1e-6, peak_strain * 100, out.size() * increment * 100,
               (last.cauchy(0, 0) - last.cauchy(1, 1)) * 1e-6,
               static_cast<long long>(last.broken_bonds),
               static_cast<long long>(bench::paper_ve().bonded_count()), steps, wall);
  return 0;
}
