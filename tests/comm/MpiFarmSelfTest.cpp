// The MPI farm on one rank (MPI_COMM_SELF): the same bits as the local farm, its checkpoint
// restarts a local farm, and bad settings are refused.
#include "comm/LocalFarm.hpp"
#include "comm/MpiFarm.hpp"
#include "tests/comm/DamagePoint.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

namespace csm::comm {
namespace {

using testing::DamagePoint;
using testing::DamageSettings;

std::vector<macro::Tensor2> shear(std::size_t n, double gamma) {
  std::vector<macro::Tensor2> F(n, macro::Tensor2::Identity());
  for (std::size_t gp = 0; gp < n; ++gp) F[gp](0, 1) = gamma * double(gp + 1);
  return F;
}

DamagePoint make_point(std::size_t gp) { return DamagePoint(gp, DamageSettings{}); }

TEST(MpiFarmSelf, MatchesTheLocalFarmBitForBit) {
  MpiFarm<DamagePoint> mpi(MPI_COMM_SELF, 6, make_point);
  LocalFarm<DamagePoint> local(6, make_point);
  std::vector<macro::PointResponse> a, b;
  for (int step = 1; step <= 3; ++step) {
    mpi.evaluate(shear(6, 1e-3 * step), true, a);
    local.evaluate(shear(6, 1e-3 * step), true, b);
    mpi.commit();
    local.commit();
  }
  for (std::size_t gp = 0; gp < 6; ++gp) {
    EXPECT_EQ(a[gp].piola, b[gp].piola);
    EXPECT_EQ(a[gp].tangent, b[gp].tangent);
  }
  EXPECT_EQ(mpi.traffic().remote_gp_evaluations, 0);
  mpi.stop();
  EXPECT_THROW(mpi.evaluate(shear(6, 0.0), false, a), std::logic_error);
}

TEST(MpiFarmSelf, CheckpointRestartsALocalFarm) {
  const std::filesystem::path path = std::filesystem::temp_directory_path() /
                                     ("csm_farm_self_" + std::to_string(::getpid()) + ".h5");
  std::filesystem::remove(path);
  MpiFarm<DamagePoint> mpi(MPI_COMM_SELF, 4, make_point);
  std::vector<macro::PointResponse> before, after;
  mpi.evaluate(shear(4, 2e-3), false, before);
  mpi.commit();
  MacroSection macro;
  macro.ints["step"] = {1};
  mpi.write_checkpoint(path, {"scene", "hash"}, macro);
  CheckpointReader reader(MPI_COMM_SELF, path, 4);
  LocalFarm<DamagePoint> restarted(
      4, [&](std::size_t gp) { return DamagePoint::unflatten(reader.state(gp)); });
  mpi.evaluate(shear(4, 1e-3), false, before);  // unloading: the committed damage shows
  restarted.evaluate(shear(4, 1e-3), false, after);
  for (std::size_t gp = 0; gp < 4; ++gp) EXPECT_EQ(before[gp].cauchy, after[gp].cauchy);
  EXPECT_GT(after[3].stats.void_ratio, 0.0);
  std::filesystem::remove(path);
}

TEST(MpiFarmSelf, BadSettingsAreRefused) {
  FarmSettings settings;
  settings.rebalance_threshold = 0.5;
  EXPECT_THROW(MpiFarm<DamagePoint>(MPI_COMM_SELF, 4, make_point, settings), std::invalid_argument);
  EXPECT_THROW(MpiFarm<DamagePoint>(MPI_COMM_SELF, 4, make_point, {}, GpGraph(3)),
               std::invalid_argument);
}

TEST(MpiFarmSelf, FactoryFailureNamesTheGp) {
  auto failing = [](std::size_t gp) -> DamagePoint {
    if (gp == 2) throw std::runtime_error("no prepared VE");
    return make_point(gp);
  };
  try {
    MpiFarm<DamagePoint> farm(MPI_COMM_SELF, 4, failing);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("gp 2: no prepared VE"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace csm::comm
