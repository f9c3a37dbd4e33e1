#pragma once
/// The 400-grain VE of the paper (Table 1 at σ0 = 7 MPa, target Z = 3.05), prepared once per
/// benchmark process, with the settings the benchmarks share.
#include "micro/Preparation.hpp"

#include <chrono>
#include <cstdio>

namespace csm::bench {

inline micro::ContactParameters paper_contacts() {
  return micro::ContactParameters::from_dimensionless(750.0, 1.0, 0.5, 6.0, 6.0, 0.1, 2.0, 7.0e6,
                                                      1.3e-4);
}

inline const micro::VolumeElement& paper_ve() {
  static const micro::VolumeElement ve = [] {
    micro::PackingSettings packing;   // 400 grains, ⟨a⟩ = 0.13 mm, s = 0.2, seed 1
    micro::PreparationSettings prep;  // σ0 = 7 MPa, Z = 3.05 ± 0.1
    micro::PreparationReport report;
    const auto start = std::chrono::steady_clock::now();
    auto prepared = micro::prepare_volume_element(packing, prep, paper_contacts(),
                                                  micro::DynamicsSettings{}, &report);
    std::fprintf(stderr,
                 "prepared 400-grain VE: Z = %.3f at compaction friction %.4f, e = %.4f, "
                 "%d compactions, %lld DEM steps, %.2f s\n",
                 report.coordination, report.compaction_friction, prepared.void_ratio(),
                 report.compactions, static_cast<long long>(report.dem_steps),
                 std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count());
    return prepared;
  }();
  return ve;
}

}  // namespace csm::bench
