#pragma once
/// Lookup of named columns in a FlatState (stateless helpers of the flatten/unflatten code).
#include "micro/FlatState.hpp"
#include "micro/Require.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace csm::micro {

/// Any row count: find_column checks only that the column exists.
inline constexpr std::size_t kAnyRows = static_cast<std::size_t>(-1);

/// Whether `table` has a column `name` (for columns added after states were first written).
template <class T>
inline bool has_column(const std::vector<StateColumn<T>>& columns, StateTable table,
                       const std::string& name) {
  return std::any_of(columns.begin(), columns.end(),
                     [&](const StateColumn<T>& c) { return c.table == table && c.name == name; });
}

/// The values of column `name` of `table`; throws std::invalid_argument naming a missing
/// column or a row count other than `rows`.
template <class T>
inline const std::vector<T>& find_column(const std::vector<StateColumn<T>>& columns,
                                         StateTable table, const std::string& name,
                                         std::size_t rows) {
  const auto it = std::find_if(columns.begin(), columns.end(), [&](const StateColumn<T>& c) {
    return c.table == table && c.name == name;
  });
  require(it != columns.end(), "unflatten: missing column '" + name + "'");
  require(rows == kAnyRows || it->values.size() == rows,
          "unflatten: column '" + name + "' has " + std::to_string(it->values.size()) +
              " rows, expected " + std::to_string(rows));
  return it->values;
}

}  // namespace csm::micro
