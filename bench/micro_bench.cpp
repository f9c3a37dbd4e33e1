// Google Benchmark of the DEM volume element: DEM throughput under slow shear, cost of one
// evaluation for axial increments with Gear and FIRE, of its tangent operators, of one increment
// by dynamic relaxation against the implicit increment, size of a serialized VE.
#include "PreparedVe.hpp"
#include "micro/CondensedTangent.hpp"
#include "micro/ContactForces.hpp"
#include "micro/ContactTangent.hpp"
#include "micro/DemStepper.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/VolumePoint.hpp"

#include <benchmark/benchmark.h>
#include <boost/archive/binary_oarchive.hpp>

#include <array>
#include <sstream>
#include <string>

namespace csm::bench {
namespace {

using micro::DynamicsSettings;
using micro::Integrator;

/// Particle-steps per second of Gear dynamics on the bonded VE under slow simple shear.
void BM_DemStepsSlowShear(benchmark::State& state) {
  micro::VolumeElement ve = paper_ve();
  const auto contact = paper_contacts();
  DynamicsSettings s;
  micro::ContactForces forces(ve, contact, s.viscous_damping);
  forces.compute(Eigen::Matrix2d::Zero(), 0.0);
  const double dt_unit = micro::time_step(ve, contact, 1.0);
  micro::DemStepper stepper(ve, s, s.time_step_factor * dt_unit, dt_unit);
  Eigen::Matrix2d shear_step = Eigen::Matrix2d::Identity();
  shear_step(0, 1) = 1.0e-7;  // γ per step: ≈ 1e-3 over a 10⁴-step measurement
  for (auto _ : state) {
    stepper.step(ve, forces, shear_step * ve.cell);
    benchmark::DoNotOptimize(forces.stress());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(ve.grain_count()));
  state.counters["ns_per_particle_step"] = benchmark::Counter(
      static_cast<double>(state.iterations() * ve.grain_count()),
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert, benchmark::Counter::kIs1000);
  state.counters["list_builds"] = static_cast<double>(forces.list_builds());
}
BENCHMARK(BM_DemStepsSlowShear)->Iterations(20000)->Unit(benchmark::kMicrosecond);

/// One evaluation: axial compression by range(1)·1e-5 from the committed prepared state.
void BM_Evaluation(benchmark::State& state) {
  DynamicsSettings s;
  s.integrator = state.range(0) == 0 ? Integrator::gear : Integrator::fire;
  s.max_steps = 200000;
  micro::VolumePoint point(paper_ve(), paper_contacts(), s, micro::TangentSettings{});
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) -= 1.0e-5 * static_cast<double>(state.range(1));
  micro::VeResponse r;
  for (auto _ : state) r = point.evaluate(F, false);
  state.counters["dem_steps"] = static_cast<double>(r.dem_steps);
  state.counters["converged"] = r.converged ? 1.0 : 0.0;
  state.counters["s22_MPa"] = r.cauchy(1, 1) * 1e-6;
  state.counters["s11_MPa"] = r.cauchy(0, 0) * 1e-6;
  state.counters["broken"] = static_cast<double>(r.broken_bonds);
  state.SetLabel(s.integrator == Integrator::gear ? "gear" : "fire");
}
BENCHMARK(BM_Evaluation)
    ->ArgsProduct({{0, 1}, {10, 100}})
    ->ArgNames({"fire", "strain_1e-5"})
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

/// An evaluation at 1e-4 axial strain with its tangent: contact (0), forward (1) or central (2)
/// differences, condensed (3); `vs_central` is ‖A − A_central‖/‖A_central‖, perturbation 1e-5.
void BM_EvaluationWithTangent(benchmark::State& state) {
  DynamicsSettings s;
  s.integrator = Integrator::fire;
  s.max_steps = 200000;
  s.force_tolerance = 1e-4;
  s.stress_tolerance = 1e-5;
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(1, 1) -= 1e-4;
  const auto tangent_settings = [](int kind) {
    micro::TangentSettings t;
    t.kind = kind == 0   ? micro::TangentKind::contact
             : kind == 3 ? micro::TangentKind::condensed
                         : micro::TangentKind::numerical;
    t.scheme = kind == 2 ? micro::DifferenceScheme::central : micro::DifferenceScheme::forward;
    t.perturbation = 1e-5;
    return t;
  };
  static const Eigen::Matrix4d reference = [&] {
    micro::VolumePoint point(paper_ve(), paper_contacts(), s, tangent_settings(2));
    return point.evaluate(F, true).tangent;
  }();
  const int kind = static_cast<int>(state.range(0));
  micro::VolumePoint point(paper_ve(), paper_contacts(), s, tangent_settings(kind));
  micro::VeResponse r;
  for (auto _ : state) r = point.evaluate(F, true);
  state.counters["dem_steps"] = static_cast<double>(r.dem_steps);
  state.counters["has_tangent"] = r.has_tangent ? 1.0 : 0.0;
  state.counters["vs_central"] = (r.tangent - reference).norm() / reference.norm();
  state.counters["A2222_GPa"] = r.tangent(3, 3) * 1e-9;
  static constexpr const char* kNames[] = {"contact", "forward", "central", "condensed"};
  state.SetLabel(kNames[kind]);
}
BENCHMARK(BM_EvaluationWithTangent)->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->Iterations(1);

/// The tangent alone of the prepared 400-grain VE relaxed at 1e-4 axial strain: the contact
/// operator (0, the baseline), the condensed tangent (1: assembly, LU and condensation), or the
/// condensed tangent again with the LU pivots of the last call kept (2: what a VolumePoint pays
/// for the tangents of a load step after its first, GrainLu.hpp).
void BM_TangentOperator(benchmark::State& state) {
  static const micro::VolumeElement ve = [] {
    micro::VolumeElement copy = paper_ve();
    Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
    F(1, 1) -= 1e-4;
    micro::drive_to(copy, F, paper_contacts(), DynamicsSettings{});
    return copy;
  }();
  const int kind = static_cast<int>(state.range(0));
  micro::GrainLu kept;
  if (kind == 2) micro::condensed_tangent(ve, paper_contacts(), &kept);
  Eigen::Matrix4d A;
  for (auto _ : state) {
    A = kind == 0   ? micro::contact_tangent(ve, paper_contacts())
        : kind == 1 ? *micro::condensed_tangent(ve, paper_contacts())
                    : *micro::condensed_tangent(ve, paper_contacts(), &kept);
    benchmark::DoNotOptimize(A);
  }
  state.counters["A2222_GPa"] = A(3, 3) * 1e-9;
  state.counters["contacts"] = static_cast<double>(ve.contacts.size());
  static constexpr const char* kNames[] = {"contact", "condensed", "condensed, pivots kept"};
  state.SetLabel(kNames[kind]);
}
BENCHMARK(BM_TangentOperator)->DenseRange(0, 2)->Unit(benchmark::kMicrosecond);

/// The paper VE compressed (F22 shortened, F11 free of any servo: the cell's width held) to
/// `strain` in increments of 5e-4 by dynamic relaxation at the default hold: the committed
/// states of BM_Increment.
const micro::VolumeElement& compressed_ve(int state_index) {
  static const std::array<micro::VolumeElement, 3> states = [] {
    std::array<micro::VolumeElement, 3> out;
    micro::VolumeElement ve = paper_ve();
    const double strains[3] = {0.0, 0.005, 0.012};
    for (int k = 0, row = 0; k < 3; ++k) {
      for (; row * 5.0e-4 < strains[k] - 1e-12; ++row) {
        Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
        F(1, 1) -= (row + 1) * 5.0e-4;
        micro::drive_to(ve, F, paper_contacts(), DynamicsSettings{});
      }
      out[k] = ve;
    }
    return out;
  }();
  return states[state_index];
}

/// One increment of 5e-4 axial strain from a committed state of the paper VE: at rest (0,
/// elastic range), at 0.5 % (1, where bonds break: the peak of this fixed-width path is near
/// 0.6 %), at 1.2 % (2, after the peak), by dynamic relaxation (solver 0) or auto (2: the
/// implicit increment with its fallback), at the default hold (stress 1e-4, force 1e-3; hold 0)
/// or a tight one (1e-8 and 1e-7; hold 1: the references of the elastic and rupture states).
void BM_Increment(benchmark::State& state) {
  const micro::VolumeElement& start = compressed_ve(static_cast<int>(state.range(0)));
  DynamicsSettings s;
  s.max_steps = 200000;
  s.solver = static_cast<micro::VeSolver>(state.range(1));
  if (state.range(2) == 1) {
    s.stress_tolerance = 1.0e-8;
    s.force_tolerance = 1.0e-7;
  }
  micro::TangentSettings tangent;
  tangent.kind = micro::TangentKind::condensed;
  Eigen::Matrix2d F = start.deformation_gradient();
  F(1, 1) -= 5.0e-4;
  micro::VeResponse r;
  for (auto _ : state) {
    micro::VolumePoint point(start, paper_contacts(), s, tangent);
    r = point.evaluate(F, false);
  }
  state.counters["dem_steps"] = static_cast<double>(r.dem_steps);
  state.counters["implicit_iterations"] = static_cast<double>(r.implicit_iterations);
  state.counters["fallback"] = r.path == micro::SolverPath::fallback ? 1.0 : 0.0;
  state.counters["converged"] = r.converged ? 1.0 : 0.0;
  state.counters["s22_MPa"] = r.cauchy(1, 1) * 1e-6;
  state.counters["broken"] = static_cast<double>(r.broken_bonds - start.broken_bonds);
  static constexpr const char* kStates[] = {"elastic", "rupture", "after peak"};
  state.SetLabel(std::string(kStates[state.range(0)]) +
                 (state.range(1) == 0 ? ", dynamic" : ", auto") +
                 (state.range(2) == 1 ? ", tight hold" : ""));
}
BENCHMARK(BM_Increment)
    ->ArgsProduct({{0, 1, 2}, {0, 2}, {0}})
    ->Args({0, 0, 1})
    ->Args({0, 2, 1})
    ->Args({1, 0, 1})
    ->Args({1, 2, 1})
    ->ArgNames({"state", "solver", "hold"})
    ->Unit(benchmark::kMillisecond);

/// Bytes of a serialized VolumePoint (committed VE and settings, binary archive).
void BM_SerializedSize(benchmark::State& state) {
  const micro::VolumePoint point(paper_ve(), paper_contacts(), DynamicsSettings{},
                                 micro::TangentSettings{});
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::ostringstream out;
    boost::archive::binary_oarchive archive(out);
    archive << point;
    bytes = out.str().size();
  }
  state.counters["bytes"] = static_cast<double>(bytes);
  state.counters["grains"] = static_cast<double>(point.committed().grain_count());
  state.counters["contacts"] = static_cast<double>(point.committed().contacts.size());
}
BENCHMARK(BM_SerializedSize)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace csm::bench

BENCHMARK_MAIN();
