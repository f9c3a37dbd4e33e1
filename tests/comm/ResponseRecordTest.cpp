// The response record and the failure-reason message round-trip bit for bit.
#include "comm/ResponseRecord.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>

namespace csm::comm {
namespace {

macro::PointResponse sample_response() {
  macro::PointResponse r;
  r.cauchy << 1.0 / 3.0, -2.5e6, 7.0e-310, -0.0;
  r.piola << 0.1, 0.2, 0.3, std::numeric_limits<double>::max();
  for (int i = 0; i < 16; ++i) r.tangent(i / 4, i % 4) = 1e9 / (i + 1);
  r.has_tangent = true;
  r.stats = {0.242, 3.05, 2.9,   123456789012LL, 1e-5, 4321,   false,
             0.125, 17,   false, true,           true, 1.0625, 2.5e-3};
  return r;
}

bool same_bits(const double* a, const double* b, int n) {
  return std::memcmp(a, b, sizeof(double) * n) == 0;
}

TEST(ResponseRecord, RoundTripWithTangentIsBitExact) {
  const macro::PointResponse in = sample_response();
  std::vector<double> record(record_length(true));
  EXPECT_EQ(record.size(), 40u);
  pack_response(in, PointStatus::not_converged, true, record.data());
  macro::PointResponse out;
  EXPECT_EQ(unpack_response(record.data(), true, out), PointStatus::not_converged);
  EXPECT_FALSE(out.ok);
  EXPECT_TRUE(out.has_tangent);
  EXPECT_TRUE(same_bits(in.cauchy.data(), out.cauchy.data(), 4));
  EXPECT_TRUE(same_bits(in.piola.data(), out.piola.data(), 4));
  EXPECT_TRUE(same_bits(in.tangent.data(), out.tangent.data(), 16));
  EXPECT_EQ(out.stats.broken_bonds, 123456789012LL);
  EXPECT_EQ(out.stats.dem_steps, 4321);
  EXPECT_FALSE(out.stats.converged);
  EXPECT_EQ(out.stats.void_ratio, 0.242);
  EXPECT_EQ(out.stats.wall_s, 0.125);
  EXPECT_EQ(out.stats.implicit_iterations, 17);
  EXPECT_FALSE(out.stats.implicit);
  EXPECT_TRUE(out.stats.fallback);
  EXPECT_TRUE(out.stats.avalanche);
  EXPECT_EQ(out.stats.largest_rupture_index, 1.0625);
  EXPECT_EQ(out.stats.kinetic_energy_density, 2.5e-3);
}

TEST(ResponseRecord, WithoutTangentIsShorterAndHasNone) {
  std::vector<double> record(record_length(false));
  EXPECT_EQ(record.size(), 24u);
  pack_response(sample_response(), PointStatus::ok, false, record.data());
  macro::PointResponse out;
  EXPECT_EQ(unpack_response(record.data(), false, out), PointStatus::ok);
  EXPECT_TRUE(out.ok);
  EXPECT_FALSE(out.has_tangent);
  EXPECT_EQ(out.tangent.norm(), 0.0);
  EXPECT_EQ(out.cauchy(0, 1), -2.5e6);
}

// docs/architecture.md gives the record's length; a record that grows must say so there.
TEST(ResponseRecord, TheLengthsDocumentedInArchitectureAreTheCodes) {
  std::ifstream in(std::string(CSM_SOURCE_DIR) + "/docs/architecture.md");
  ASSERT_TRUE(in) << "docs/architecture.md is missing";
  std::ostringstream text;
  text << in.rdbuf();
  std::smatch m;
  const std::string page = text.str();
  ASSERT_TRUE(std::regex_search(page, m, std::regex(R"(packed as (\d+) doubles \((\d+) with A\))")))
      << "docs/architecture.md no longer says \"packed as N doubles (M with A)\"";
  EXPECT_EQ(std::stoul(m[1].str()), record_length(false));
  EXPECT_EQ(std::stoul(m[2].str()), record_length(true));
}

TEST(ResponseRecord, ReasonsRoundTripWithSpacesAndEmptyTexts) {
  const ReasonList in{
      {3, "VE out of budget after 2000 steps"}, {17, ""}, {4000000000ULL, "a 12 b\nc"}};
  EXPECT_EQ(unpack_reasons(pack_reasons(in)), in);
  EXPECT_TRUE(unpack_reasons("").empty());
  EXPECT_THROW((void)unpack_reasons("3 50 short"), std::runtime_error);
}

}  // namespace
}  // namespace csm::comm
