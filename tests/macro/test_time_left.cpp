// The time left of the progress line replayed on recorded curves (tests/macro/data/README.md):
// after the peak, the estimate at every row is checked against the time the run really took
// from there to its end.
#include "macro/TimeLeft.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace csm::macro {
namespace {

// The rows of a CSV with the columns step, axial_strain, q, wall_s.
std::vector<CurveRow> recorded(const std::string& name) {
  std::ifstream in(std::string(CSM_SOURCE_DIR) + "/tests/macro/data/" + name);
  std::vector<CurveRow> rows;
  std::string line;
  std::getline(in, line);
  EXPECT_EQ(line, "step,axial_strain,q,wall_s") << name;
  while (std::getline(in, line)) {
    std::stringstream fields(line);
    CurveRow r;
    char comma = 0;
    fields >> r.step >> comma >> r.axial_strain >> comma >> r.q >> comma >> r.wall_s;
    rows.push_back(r);
  }
  return rows;
}

// The largest relative error of the estimates after the peak against the true remainder (the
// wall time of the rows after it) while more than two rows are left, the largest error in rows'
// costs over the last two (a run under path following ends on the first row at or past its
// final strain, which the strain left cannot foresee), and how many rows had an estimate.
struct Replay {
  double worst = 0.0;
  double worst_at_end_in_rows = 0.0;
  int estimates = 0;
  int unknown_before_peak = 0;
};

Replay replay(const std::vector<CurveRow>& rows, std::size_t peak, double final_strain) {
  Replay out;
  for (std::size_t n = 1; n < rows.size(); ++n) {
    const std::vector<CurveRow> so_far(rows.begin(), rows.begin() + static_cast<long>(n));
    const TimeLeft left = estimate_time_left(so_far, final_strain);
    if (n <= peak + 1) {
      out.unknown_before_peak += left.known ? 0 : 1;
      continue;
    }
    if (!left.known) continue;
    double truth = 0.0;
    for (std::size_t i = n; i < rows.size(); ++i) truth += rows[i].wall_s;
    if (rows.size() - n > 2)
      out.worst = std::max(out.worst, std::abs(left.seconds - truth) / truth);
    else
      out.worst_at_end_in_rows =
          std::max(out.worst_at_end_in_rows, std::abs(left.seconds - truth) / rows[n].wall_s);
    ++out.estimates;
  }
  return out;
}

TEST(TimeLeft, TheDemoAfterItsPeakIsWithinAThirdOfTheTrueRemainder) {
  const std::vector<CurveRow> rows = recorded("fbs02-demo-reconstructed.csv");
  ASSERT_EQ(rows.size(), 95u);
  const Replay r = replay(rows, 12, 0.07);  // the peak is row 13
  EXPECT_EQ(r.unknown_before_peak, 13);     // never a number before the peak
  EXPECT_EQ(r.estimates, 95 - 13 - kRowsAfterPeak);
  EXPECT_LT(r.worst, 0.33);  // 32 % at 3.85 %: the rows after 4 % cost 1.5 times those before
  EXPECT_LT(r.worst_at_end_in_rows, 1.0);
  // The linear extrapolation of the whole run's cost, as the progress line had it, is off by
  // three quarters just after the peak: the replay tells the two apart.
  const std::vector<CurveRow> first(rows.begin(), rows.begin() + 17);
  double elapsed = 0.0, truth = 0.0;
  for (const CurveRow& row : first) elapsed += row.wall_s;
  for (std::size_t i = 17; i < rows.size(); ++i) truth += rows[i].wall_s;
  const double linear = elapsed * (0.07 - first.back().axial_strain) / first.back().axial_strain;
  EXPECT_GT(std::abs(linear - truth) / truth, 0.7);
  EXPECT_DOUBLE_EQ(estimate_time_left(first, 0.07).at_cost_so_far, linear);
}

TEST(TimeLeft, ARealBandRunAfterItsPeakIsWithinTenPerCent) {
  const std::vector<CurveRow> rows = recorded("band-run.csv");
  ASSERT_EQ(rows.size(), 18u);
  const Replay r = replay(rows, 13, 0.009);  // the peak is row 14
  EXPECT_EQ(r.unknown_before_peak, 14);
  EXPECT_EQ(r.estimates, 1);  // row 17, three rows past the peak; row 18 is the end
  EXPECT_LT(r.worst_at_end_in_rows, 0.10);
}

TEST(TimeLeft, NothingIsLeftAtTheEndAndNothingIsKnownWithoutRows) {
  std::vector<CurveRow> rows = recorded("band-run.csv");
  const TimeLeft end = estimate_time_left(rows, 0.009);
  EXPECT_TRUE(end.known);
  EXPECT_EQ(end.seconds, 0.0);
  EXPECT_FALSE(estimate_time_left({}, 0.009).known);
}

}  // namespace
}  // namespace csm::macro
