#pragma once
/// The macro state in a checkpoint: macro::MacroState as the named arrays of a MacroSection.
///
/// Every number is stored exactly (doubles as float64, counters as int64), so a restart
/// resumes from the same bits. The curve rows are stored column by column.
#include "comm/Checkpoint.hpp"
#include "macro/MacroState.hpp"

#include <string>

namespace csm::app {

comm::MacroSection to_macro_section(const macro::MacroState& state);

/// Throws comm::CheckpointError naming a missing or inconsistent array. A checkpoint without
/// the curve's equilibrium columns (older csm) loads with residual_ratio NaN and equilibrium 0;
/// `warning`, if given, then says so.
macro::MacroState from_macro_section(const comm::MacroSection& section,
                                     std::string* warning = nullptr);

}  // namespace csm::app
