#pragma once
/// The time a run has left, estimated from the cost per unit of strain of its recent rows.
///
/// A brittle specimen's load steps cost several times more after its peak than before it (the
/// paper's compression: 117 s to the peak at 1.5 %, 2900 s for the rest to 7 %), so the rows
/// before the peak say little about the time left: before the peak, and until a few rows after
/// it, the estimate is not known. Then it is the post-peak rows' cost per unit of strain, over
/// the recent half of them, times the strain left, and at least one such row's cost. Owns
/// nothing; a function of the curve.
#include "macro/MacroState.hpp"

#include <vector>

namespace csm::macro {

/// The estimate, or why there is none.
struct TimeLeft {
  bool known = false;
  double seconds = 0.0;  ///< when known
  /// When not known: the linear extrapolation of the whole run's cost, for information.
  double at_cost_so_far = 0.0;
};

/// Rows after the peak before an estimate is given; the peak is the row of the largest |q|,
/// passed once the last row's |q| is below it by kPeakDrop of it.
inline constexpr int kRowsAfterPeak = 3;
inline constexpr double kPeakDrop = 0.02;

/// The time left to reach final_axial_strain (a magnitude) after the last row of `curve`.
TimeLeft estimate_time_left(const std::vector<CurveRow>& curve, double final_axial_strain);

}  // namespace csm::macro
