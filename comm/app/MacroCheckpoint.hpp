#pragma once
/// The macro state in a checkpoint: macro::MacroState as the named arrays of a MacroSection.
///
/// Every number is stored exactly (doubles as float64, counters as int64), so a restart
/// resumes from the same bits. The curve rows are stored column by column.
#include "comm/Checkpoint.hpp"
#include "macro/MacroState.hpp"

namespace csm::app {

comm::MacroSection to_macro_section(const macro::MacroState& state);

/// Throws comm::CheckpointError naming a missing or inconsistent array.
macro::MacroState from_macro_section(const comm::MacroSection& section);

}  // namespace csm::app
