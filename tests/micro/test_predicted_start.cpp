// The predicted trial start (dem.trial_start: predicted): the committed state's linearised
// fluctuation X against the fluctuation a relaxation finds, and what starting along it saves.
#include "MicroTestSupport.hpp"
#include "micro/RelaxedFluctuations.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace csm::micro {
namespace {

/// The prepared VE relaxed once more under `start` and committed, as a gp.
VolumePoint relaxed_point(TrialStart start) {
  DynamicsSettings dynamics = testing::quasi_static();
  dynamics.trial_start = start;
  VolumePoint point(testing::prepared_ve(), testing::table1(), dynamics, {});
  EXPECT_TRUE(point.evaluate(Eigen::Matrix2d::Identity(), false).converged);
  point.commit();
  return point;
}

/// A small mixed increment: shortening, lateral expansion and shear.
Eigen::Matrix2d small_increment(const Eigen::Matrix2d& F, double size) {
  Eigen::Matrix2d dF;
  dF << 0.3 * size, 0.2 * size, 0.0, -size;
  return F + dF;
}

/// (ds, dθ) of every grain from `from` to `to`, 3 per grain.
Eigen::VectorXd grain_change(const VolumeElement& from, const VolumeElement& to) {
  Eigen::VectorXd change(3 * static_cast<Eigen::Index>(from.grain_count()));
  for (std::size_t g = 0; g < from.grain_count(); ++g) {
    const auto row = static_cast<Eigen::Index>(3 * g);
    change(row) = to.grains.sx[g] - from.grains.sx[g];
    change(row + 1) = to.grains.sy[g] - from.grains.sy[g];
    change(row + 2) = to.grains.theta[g] - from.grains.theta[g];
  }
  return change;
}

// A bonded VE answers an increment of 1e-5 linearly: the grains' change that its relaxation
// finds is X:ΔF of the committed state, once the relaxation's rigid drift of the packing (a
// zero mode that K's pinned grain takes out) is removed; rattlers, which X leaves at rest, are
// left out.
TEST(PredictedStart, TheRelaxedFluctuationIsTheLinearisedOne) {
  VolumePoint point = relaxed_point(TrialStart::committed);
  const VolumeElement committed = point.committed();
  const auto rates = grain_fluctuation_rates(committed, testing::table1());
  ASSERT_TRUE(rates.has_value());
  const Eigen::Matrix2d F = small_increment(committed.deformation_gradient(), 1.0e-5);
  const Eigen::Matrix2d dF = F - committed.deformation_gradient();
  const Eigen::VectorXd predicted =
      *rates * Eigen::Vector4d(dF(0, 0), dF(0, 1), dF(1, 0), dF(1, 1));
  const VeResponse r = point.evaluate(F, false);
  ASSERT_TRUE(r.converged) << r.failure;
  Eigen::VectorXd found = grain_change(committed, *point.trial());
  Eigen::Vector2d drift = Eigen::Vector2d::Zero();
  int moving = 0;
  for (Eigen::Index g = 0; 3 * g < predicted.size(); ++g) {
    if (predicted.segment<2>(3 * g).isZero()) continue;
    drift += found.segment<2>(3 * g) - predicted.segment<2>(3 * g);
    ++moving;
  }
  ASSERT_GT(moving, 80);  // of 100 grains
  drift /= moving;
  double misfit = 0.0, size = 0.0;
  for (Eigen::Index g = 0; 3 * g < predicted.size(); ++g) {
    if (predicted.segment<2>(3 * g).isZero()) continue;
    found.segment<2>(3 * g) -= drift;
    misfit += (found.segment<3>(3 * g) - predicted.segment<3>(3 * g)).squaredNorm();
    size += predicted.segment<3>(3 * g).squaredNorm();
  }
  EXPECT_LT(std::sqrt(misfit / size), 0.05);
}

// Started along X:ΔF, a trial of an increment of 1e-4 holds in far fewer DEM steps than from
// rest, and at the stress the trial from rest relaxes to within the hold's tolerance.
TEST(PredictedStart, ALinearTrialHoldsSoonerAtTheSameStress) {
  VolumePoint from_rest = relaxed_point(TrialStart::committed);
  VolumePoint predicted = relaxed_point(TrialStart::predicted);
  const Eigen::Matrix2d F = small_increment(from_rest.committed().deformation_gradient(), 1.0e-4);
  const VeResponse a = from_rest.evaluate(F, false);
  const VeResponse b = predicted.evaluate(F, false);
  ASSERT_TRUE(a.converged && b.converged) << a.failure << b.failure;
  EXPECT_LT(b.dem_steps, a.dem_steps / 2) << a.dem_steps << " from rest";
  EXPECT_LT((b.cauchy - a.cauchy).norm() / a.cauchy.norm(), 1.0e-4);
}

// The prediction is a function of the committed state: the same F answered after a rollback,
// and by a copy rebuilt from the committed state's columns, gives the same stress exactly.
TEST(PredictedStart, ATrialIsAFunctionOfTheCommittedStateAndF) {
  VolumePoint point = relaxed_point(TrialStart::predicted);
  const Eigen::Matrix2d F = small_increment(point.committed().deformation_gradient(), 3.0e-4);
  const VeResponse first = point.evaluate(F, false);
  point.rollback();
  const VeResponse again = point.evaluate(F, false);
  VolumePoint copy = VolumePoint::unflatten(point.flatten());
  const VeResponse rebuilt = copy.evaluate(F, false);
  ASSERT_TRUE(first.converged) << first.failure;
  EXPECT_TRUE(first.cauchy == again.cauchy);  // exact, component by component
  EXPECT_TRUE(first.cauchy == rebuilt.cauchy);
  EXPECT_EQ(first.dem_steps, again.dem_steps);
  EXPECT_EQ(first.dem_steps, rebuilt.dem_steps);
}

}  // namespace
}  // namespace csm::micro
