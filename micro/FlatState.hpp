#pragma once
/// Plain typed arrays of one volume element's complete state, for storage formats.
///
/// A VE's state decomposes into three tables: `ve` (one row: cell, time, counters), `grain`
/// (one row per grain) and `contact` (one row per contact). Each column is a named array of
/// doubles or of 64-bit integers whose length is the row count of its table. micro/ fills and
/// reads these columns (bit-exact round trip); comm/ decides how they are laid out on disk
/// (flat datasets with per-gp offsets), so micro/ knows nothing of HDF5.
#include <cstdint>
#include <string>
#include <vector>

namespace csm::micro {

/// The tables of a flattened VE state.
enum class StateTable : int { ve = 0, grain = 1, contact = 2 };

/// One named column of a table.
template <class T>
struct StateColumn {
  StateTable table;
  std::string name;
  std::vector<T> values;
};

/// All columns of one VE; the column set and order are the same for every VE of a format version.
struct FlatState {
  std::vector<StateColumn<double>> reals;
  std::vector<StateColumn<std::int64_t>> ints;
};

}  // namespace csm::micro
