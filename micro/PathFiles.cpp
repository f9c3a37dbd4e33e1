#include "micro/PathFiles.hpp"

#include "micro/Require.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <iterator>
#include <sstream>

namespace csm::micro {
namespace {

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

std::vector<std::string> split(const std::string& line) {
  std::vector<std::string> fields;
  std::stringstream stream(line);
  std::string field;
  while (std::getline(stream, field, ',')) fields.push_back(trim(field));
  return fields;
}

/// A field as a message quotes it: at most 40 characters, and its length when longer.
std::string shown(const std::string& field) {
  if (field.size() <= 40) return field;
  return field.substr(0, 40) + "... (" + std::to_string(field.size()) + " characters)";
}

/// Reads `count` finite numbers of one CSV line; `where` names source and line in errors.
std::vector<double> numbers(const std::string& line, std::size_t count, const std::string& where) {
  // Counted before splitting: a line of 10⁷ commas must not become 10⁷ strings first.
  const auto commas = static_cast<std::size_t>(std::count(line.begin(), line.end(), ','));
  require(commas + 1 == count, where + ": expected " + std::to_string(count) +
                                   " comma-separated values, found " + std::to_string(commas + 1));
  auto fields = split(line);
  if (fields.size() + 1 == count) fields.emplace_back();  // getline drops a trailing empty field
  std::vector<double> values;
  for (const auto& f : fields) {
    char* end = nullptr;
    const double v = std::strtod(f.c_str(), &end);
    // The whole field must be the number: a NUL byte inside it would end c_str() early.
    require(!f.empty() && end == f.c_str() + f.size() && std::isfinite(v),
            where + ": '" + shown(f) + "' is not a finite number");
    values.push_back(v);
  }
  return values;
}

/// The next line that is not blank; false at the end of the stream.
bool next_line(std::istream& in, std::string& line, int& number) {
  while (std::getline(in, line)) {
    ++number;
    if (!trim(line).empty()) return true;
  }
  return false;
}

}  // namespace

std::vector<PathRow> read_path(std::istream& in, const std::string& source) {
  std::string line;
  int number = 0;
  require(next_line(in, line, number),
          source + ": empty path file (need a header F11,F12,F21,F22)");
  require(std::count(line.begin(), line.end(), ',') == 3,
          source + ":" + std::to_string(number) +
              ": the header must name 4 components, e.g. F11,F12,F21,F22");
  const auto header = split(line);
  static const char* kComponents[4] = {"11", "12", "21", "22"};
  require(header.size() == 4, source + ":" + std::to_string(number) +
                                  ": the header must name 4 components, e.g. F11,F12,F21,F22");
  PathRow pattern;
  for (int k = 0; k < 4; ++k) {
    const std::string& h = header[k];
    require(h.size() == 3 && (h[0] == 'F' || h[0] == 's') && h.substr(1) == kComponents[k],
            source + ":" + std::to_string(number) + ": column " + std::to_string(k + 1) +
                " must be F" + kComponents[k] + " or s" + kComponents[k] + ", got '" + h + "'");
    pattern.stress_controlled[k] = h[0] == 's';
  }
  std::vector<PathRow> rows;
  while (next_line(in, line, number)) {
    const auto v = numbers(line, 4, source + ":" + std::to_string(number));
    PathRow row = pattern;
    for (int k = 0; k < 4; ++k) row.value[k] = v[k];
    for (int k = 0; k < 4; ++k) {
      const double bound = row.stress_controlled[k] ? kMaxPathStress : kMaxPathGradient;
      require(std::abs(v[k]) <= bound,
              source + ":" + std::to_string(number) + ": column " + std::to_string(k + 1) + " = " +
                  std::to_string(v[k]) + " is beyond the path's range |value| <= " +
                  std::to_string(bound) + (row.stress_controlled[k] ? " Pa" : ""));
    }
    const bool whole_f = std::none_of(std::begin(row.stress_controlled),
                                      std::end(row.stress_controlled), [](bool s) { return s; });
    // F11 F22 − F12 F21: a deformation gradient with det F <= 0 flattens or inverts the cell.
    require(!whole_f || v[0] * v[3] - v[1] * v[2] > 0.0,
            source + ":" + std::to_string(number) +
                ": det F = " + std::to_string(v[0] * v[3] - v[1] * v[2]) +
                " must be > 0 (the cell would be flattened or inverted)");
    rows.push_back(row);
  }
  require(!rows.empty(), source + ": the path has a header but no rows");
  return rows;
}

Packing read_packing(std::istream& in, const std::string& source) {
  std::string line;
  int number = 0;
  require(next_line(in, line, number), source + ": empty packing file");
  const std::string prefix = "# cell";
  require(
      trim(line).rfind(prefix, 0) == 0,
      source + ":" + std::to_string(number) + ": the first line must be '# cell H11,H12,H21,H22'");
  const auto h =
      numbers(trim(line).substr(prefix.size()), 4, source + ":" + std::to_string(number));
  Packing packing;
  packing.cell << h[0], h[1], h[2], h[3];
  require(packing.cell.determinant() > 0.0,
          source + ":" + std::to_string(number) + ": the cell matrix must have det H > 0");
  require(next_line(in, line, number) && split(line) == std::vector<std::string>{"x", "y", "r"},
          source + ":" + std::to_string(number) + ": the second line must be the header x,y,r");
  while (next_line(in, line, number)) {
    const auto v = numbers(line, 3, source + ":" + std::to_string(number));
    require(v[2] > 0.0, source + ":" + std::to_string(number) + ": radius must be > 0");
    packing.disks.emplace_back(v[0], v[1], v[2]);
  }
  require(packing.disks.size() >= 2, source + ": a packing needs at least two disks");
  return packing;
}

}  // namespace csm::micro
