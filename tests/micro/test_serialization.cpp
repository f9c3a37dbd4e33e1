// Boost.Serialization and flatten/unflatten round trips: a restored VE continues bit-for-bit.
#include "MicroTestSupport.hpp"
#include "micro/QuasiStaticDriver.hpp"
#include "micro/VolumePoint.hpp"

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <gtest/gtest.h>

#include <cstring>
#include <sstream>

namespace csm::micro {
namespace {

template <class T>
std::string save(const T& object) {
  std::ostringstream out;
  {
    boost::archive::binary_oarchive archive(out);
    archive << object;
  }
  return out.str();
}

template <class T>
T load(const std::string& bytes) {
  std::istringstream in(bytes);
  boost::archive::binary_iarchive archive(in);
  T object;
  archive >> object;
  return object;
}

bool same_response(const VeResponse& a, const VeResponse& b) {
  return std::memcmp(a.cauchy.data(), b.cauchy.data(), 4 * sizeof(double)) == 0 &&
         std::memcmp(a.piola.data(), b.piola.data(), 4 * sizeof(double)) == 0 &&
         a.dem_steps == b.dem_steps && a.broken_bonds == b.broken_bonds &&
         a.coordination == b.coordination;
}

Eigen::Matrix2d shear(double gamma) {
  Eigen::Matrix2d F = Eigen::Matrix2d::Identity();
  F(0, 1) = gamma;
  return F;
}

TEST(Serialization, RestoredVolumePointContinuesBitForBit) {
  DynamicsSettings dyn = testing::quasi_static();
  dyn.force_tolerance = 1e-4;
  dyn.stress_tolerance = 1e-5;
  VolumePoint original(testing::prepared_ve(), testing::table1(), dyn, {});
  ASSERT_TRUE(original.evaluate(shear(2e-3), false).converged);
  original.commit();
  const std::string bytes = save(original);
  VolumePoint restored = load<VolumePoint>(bytes);
  EXPECT_EQ(save(restored), bytes);
  for (double gamma : {4e-3, 6e-3}) {
    const VeResponse a = original.evaluate(shear(gamma), false);
    const VeResponse b = restored.evaluate(shear(gamma), false);
    ASSERT_TRUE(a.converged) << a.failure;
    EXPECT_TRUE(same_response(a, b));
    original.commit();
    restored.commit();
  }
  EXPECT_EQ(save(original), save(restored));
  std::printf("serialized 100-grain VolumePoint: %zu bytes\n", bytes.size());
}

TEST(Serialization, FlattenUnflattenIsExactAndContinuesBitForBit) {
  VolumeElement a = testing::prepared_ve();
  ASSERT_FALSE(drive_to(a, shear(1e-3), testing::table1(), testing::quasi_static()).failure.size());
  VolumeElement b = VolumeElement::unflatten(a.flatten());
  EXPECT_EQ(save(a), save(b));
  const VeResponse ra = drive_to(a, shear(3e-3), testing::table1(), testing::quasi_static());
  const VeResponse rb = drive_to(b, shear(3e-3), testing::table1(), testing::quasi_static());
  EXPECT_TRUE(same_response(ra, rb));
  EXPECT_EQ(save(a), save(b));
}

TEST(Serialization, VolumePointFlattenCarriesSettingsAndContinuesBitForBit) {
  DynamicsSettings dyn = testing::quasi_static();
  dyn.integrator = Integrator::fire;
  dyn.max_steps = 123456;
  TangentSettings tangent;
  tangent.kind = TangentKind::contact;
  tangent.perturbation = 3e-6;
  VolumePoint original(testing::prepared_ve(), testing::table1(1.0), dyn, tangent);
  ASSERT_TRUE(original.evaluate(shear(1e-3), false).converged);
  original.commit();
  VolumePoint restored = VolumePoint::unflatten(original.flatten());
  EXPECT_EQ(save(restored), save(original));
  EXPECT_EQ(restored.dynamics().integrator, Integrator::fire);
  EXPECT_EQ(restored.dynamics().max_steps, 123456);
  EXPECT_EQ(restored.tangent_settings().kind, TangentKind::contact);
  EXPECT_EQ(restored.contact().nf, 1.0);
  const VeResponse a = original.evaluate(shear(2e-3), true);
  const VeResponse b = restored.evaluate(shear(2e-3), true);
  EXPECT_TRUE(same_response(a, b));
  EXPECT_EQ(a.tangent, b.tangent);
  FlatState incomplete = original.flatten();
  incomplete.ints.pop_back();
  EXPECT_THROW(VolumePoint::unflatten(incomplete), std::invalid_argument);
}

TEST(Serialization, UnflattenRejectsInconsistentColumns) {
  const FlatState good = testing::prepared_ve().flatten();
  FlatState missing = good;
  missing.reals.erase(missing.reals.begin() + 3);  // H22
  EXPECT_THROW(
      {
        try {
          VolumeElement::unflatten(missing);
        } catch (const std::invalid_argument& e) {
          EXPECT_NE(std::string(e.what()).find("'H22'"), std::string::npos) << e.what();
          throw;
        }
      },
      std::invalid_argument);
  FlatState short_column = good;
  for (auto& c : short_column.reals)
    if (c.name == "theta") c.values.pop_back();
  EXPECT_THROW(VolumeElement::unflatten(short_column), std::invalid_argument);
  FlatState bad_index = good;
  for (auto& c : bad_index.ints)
    if (c.name == "j") c.values[0] = 100000;
  EXPECT_THROW(VolumeElement::unflatten(bad_index), std::invalid_argument);
  FlatState unsorted = good;
  for (auto& c : unsorted.ints)
    if (c.name == "i" || c.name == "j") std::swap(c.values[0], c.values[1]);
  EXPECT_THROW(VolumeElement::unflatten(unsorted), std::invalid_argument);
}

}  // namespace
}  // namespace csm::micro
