// docs/outputs.md lists the columns of curve.csv, one table row each, in the order the code
// writes them (CurveCsvWriter::header).
#include "macro/CurveCsvWriter.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

namespace csm::macro {
namespace {

std::vector<std::string> header_columns() {
  std::vector<std::string> columns;
  std::stringstream header(CurveCsvWriter::header);
  for (std::string column; std::getline(header, column, ',');) columns.push_back(column);
  return columns;
}

// The first cell of each table row after the "## curve.csv" heading, when it is `code`.
std::vector<std::string> documented_columns() {
  std::ifstream in(std::string(CSM_SOURCE_DIR) + "/docs/outputs.md");
  std::vector<std::string> columns;
  bool in_section = false;
  const std::regex row(R"(^\| `([a-z0-9_]+)` \|)");
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("## ", 0) == 0) in_section = line == "## curve.csv";
    std::smatch m;
    if (in_section && std::regex_search(line, m, row)) columns.push_back(m[1].str());
  }
  return columns;
}

TEST(DocumentedOutputs, OutputsMdListsEveryCurveColumnInOrder) {
  const std::vector<std::string> code = header_columns();
  ASSERT_EQ(code.size(), 19u);
  EXPECT_EQ(documented_columns(), code);
}

}  // namespace
}  // namespace csm::macro
