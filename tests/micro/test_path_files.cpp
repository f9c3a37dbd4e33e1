// Readers of PATH.csv and of packing files: accepted forms and named errors.
#include "MicroTestSupport.hpp"
#include "micro/PathFiles.hpp"

#include <gtest/gtest.h>

#include <sstream>

namespace csm::micro {
namespace {

std::vector<PathRow> path(const std::string& text) {
  std::istringstream in(text);
  return read_path(in, "PATH.csv");
}

std::string path_error(const std::string& text) {
  return testing::invalid_argument_message([&] { path(text); });
}

TEST(PathFiles, MixedControlHeaderAndRows) {
  const auto rows = path("s11,F12,F21,F22\n-7e6,0,0,0.999\n\n-7e6, 0, 0, 0.998\n");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_TRUE(rows[0].stress_controlled[0]);
  EXPECT_FALSE(rows[0].stress_controlled[3]);
  EXPECT_EQ(rows[0].value[0], -7e6);
  EXPECT_EQ(rows[1].value[3], 0.998);
}

TEST(PathFiles, ErrorsNameTheLineAndTheProblem) {
  EXPECT_NE(path_error("F11,F21,F12,F22\n1,0,0,1\n").find("column 2 must be F12 or s12"),
            std::string::npos);
  EXPECT_NE(path_error("F11,F12,F21,F22\n1,0,0\n").find("PATH.csv:2: expected 4"),
            std::string::npos);
  EXPECT_NE(path_error("F11,F12,F21,F22\n1,0,x,1\n").find("'x' is not a finite number"),
            std::string::npos);
  EXPECT_NE(path_error("F11,F12,F21,F22\n1,0,nan,1\n").find("not a finite"), std::string::npos);
  EXPECT_NE(path_error("F11,F12,F21,F22\n").find("no rows"), std::string::npos);
  EXPECT_NE(path_error("").find("empty path file"), std::string::npos);
}

TEST(PathFiles, PackingFile) {
  std::istringstream in("# cell 1e-3,0,0,2e-3\nx,y,r\n1e-4,2e-4,1e-4\n3e-4,2e-4,1e-4\n");
  const Packing p = read_packing(in, "PACK.csv");
  EXPECT_EQ(p.cell(1, 1), 2e-3);
  ASSERT_EQ(p.disks.size(), 2u);
  EXPECT_EQ(p.disks[1].x(), 3e-4);
  std::istringstream bad("# cell 1e-3,0,0,-2e-3\nx,y,r\n");
  EXPECT_THROW(read_packing(bad, "PACK.csv"), std::invalid_argument);
  std::istringstream no_header("# cell 1e-3,0,0,2e-3\n1,2,3\n");
  EXPECT_THROW(read_packing(no_header, "PACK.csv"), std::invalid_argument);
  std::istringstream negative("# cell 1e-3,0,0,2e-3\nx,y,r\n1,2,-3\n4,5,6\n");
  EXPECT_THROW(read_packing(negative, "PACK.csv"), std::invalid_argument);
}

}  // namespace
}  // namespace csm::micro
