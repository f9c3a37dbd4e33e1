// A VE's tangent reused within a load step while its contacts keep their status
// (tangent.reuse_while_status_holds): the same stress, the last tangent where the status holds,
// a fresh one where it does not, and after a rollback.
#include "MicroTestSupport.hpp"
#include "micro/ContactLinearisation.hpp"
#include "micro/VolumePoint.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstdio>

namespace csm::micro {
namespace {

using testing::axial;

TangentSettings condensed(bool reuse) {
  TangentSettings t;
  t.kind = TangentKind::condensed;
  t.reuse_while_status_holds = reuse;
  return t;
}

/// Every entry of a and b has the same bit pattern.
template <class M>
bool same_bits(const M& a, const M& b) {
  return std::equal(a.data(), a.data() + a.size(), b.data(), [](double x, double y) {
    return std::bit_cast<std::uint64_t>(x) == std::bit_cast<std::uint64_t>(y);
  });
}

std::vector<std::uint64_t> status_of_trial(const VolumePoint& point) {
  return status_signature(linearise_contacts(*point.trial(), point.contact()));
}

/// The prepared VE and a twin that computes every tangent afresh.
struct Twins {
  VolumePoint reusing{testing::prepared_ve(), testing::table1(), testing::quasi_static(),
                      condensed(true)};
  VolumePoint fresh{testing::prepared_ve(), testing::table1(), testing::quasi_static(),
                    condensed(false)};
};

// Two iterates a step apart by 1e-5 of strain, the status unchanged: the second answers with the
// first's tangent (the fresh one differs only by its geometric terms: 1.1e-5 relative here),
// and its stress is the fresh twin's to the bit.
TEST(VolumePoint, ATangentIsReusedWhileTheContactStatusHolds) {
  Twins t;
  const VeResponse first = t.reusing.evaluate(axial(5e-4), true);
  const VeResponse first_fresh = t.fresh.evaluate(axial(5e-4), true);
  ASSERT_TRUE(first.converged && first_fresh.converged);
  EXPECT_TRUE(same_bits(first.tangent, first_fresh.tangent));
  const std::vector<std::uint64_t> status = status_of_trial(t.reusing);
  const VeResponse second = t.reusing.evaluate(axial(5.1e-4), true);
  const VeResponse second_fresh = t.fresh.evaluate(axial(5.1e-4), true);
  ASSERT_TRUE(second.converged && second_fresh.converged);
  ASSERT_EQ(status_of_trial(t.reusing), status) << "the status changed: no reuse to test";
  EXPECT_TRUE(same_bits(second.cauchy, second_fresh.cauchy));
  EXPECT_TRUE(same_bits(second.tangent, first.tangent));
  EXPECT_FALSE(same_bits(second.tangent, second_fresh.tangent));
  const double drift = (second.tangent - second_fresh.tangent).norm() / second_fresh.tangent.norm();
  std::printf("  reused against fresh tangent: %.3e relative\n", drift);
  EXPECT_LT(drift, 1e-4);  // 1.1e-5 measured
}

// A trial whose contacts changed status gets a fresh tangent; so does the first trial after a
// rollback, whatever its status: the reuse never crosses a load step.
TEST(VolumePoint, AChangedStatusOrARollbackGivesAFreshTangent) {
  Twins t;
  ASSERT_TRUE(t.reusing.evaluate(axial(5e-4), true).converged);
  const std::vector<std::uint64_t> status = status_of_trial(t.reusing);
  const VeResponse far = t.reusing.evaluate(axial(4e-3), true);
  const VeResponse far_fresh = t.fresh.evaluate(axial(4e-3), true);
  ASSERT_TRUE(far.converged && far_fresh.converged);
  ASSERT_NE(status_of_trial(t.reusing), status) << "the status held: no change to test";
  EXPECT_TRUE(same_bits(far.tangent, far_fresh.tangent));
  t.reusing.rollback();
  t.fresh.rollback();
  ASSERT_TRUE(t.reusing.evaluate(axial(5e-4), true).converged);
  const VeResponse again = t.reusing.evaluate(axial(5.1e-4), true);
  VolumePoint other{testing::prepared_ve(), testing::table1(), testing::quasi_static(),
                    condensed(false)};
  const VeResponse once = other.evaluate(axial(5e-4), true);
  ASSERT_TRUE(again.converged && once.converged);
  EXPECT_TRUE(same_bits(again.tangent, once.tangent)) << "the reuse started afresh after rollback";
}

}  // namespace
}  // namespace csm::micro
