#pragma once
/// The one-line progress report of a converged load step, for the terminal and the log.
#include "macro/MacroState.hpp"

#include <string>

namespace csm::macro {

/// "step 12  axial 1.2000e-02  q 3.210e+07 Pa  Newton 4  wall 1.23 s  elapsed 45.6 s  left ~80 s".
/// Elapsed is the sum of the rows' wall times of `state`; the time left extrapolates it
/// linearly in axial strain to final_axial_strain (a magnitude).
std::string progress_line(const CurveRow& row, const MacroState& state, double final_axial_strain);

}  // namespace csm::macro
