// Malformed scenes: each is rejected with one SceneError naming the full key path and the line.
#include "SceneFixtures.hpp"
#include "config/SceneError.hpp"
#include "config/SceneFile.hpp"

#include <gtest/gtest.h>

#include <fstream>

namespace csm::config {
namespace {

using testing::kMinimalScene;
using testing::minimal_with;

struct Malformed {
  std::string label;  ///< the test's name
  std::string text;   ///< the whole scene
  std::string key;    ///< the key path the error must name ("" = the document)
  int line;           ///< the line it must name (0 = none)
};

std::ostream& operator<<(std::ostream& out, const Malformed& m) { return out << m.label; }

/// The minimal scene (lines 1-9) plus `extra` from line 10 on.
Malformed appended(std::string label, const std::string& extra, std::string key, int line) {
  return {std::move(label), kMinimalScene + extra, std::move(key), line};
}

const Malformed kCases[] = {
    appended("UnknownSection", "contacts:\n  friction: 0.5\n", "contacts", 10),
    appended("UnknownNestedKey", "contact:\n  fricton: 0.5\n", "contact.fricton", 11),
    {"MissingRequiredKey", minimal_with("  nx: 2\n", ""), "specimen.nx", 2},
    {"MissingRequiredEnum", minimal_with("  test: compression\n", ""), "loading.test", 7},
    {"MissingRequiredSection",
     "loading:\n  test: compression\n  confining_pressure: 7e6\n  final_axial_strain: 0.05\n",
     "specimen.width", 0},
    appended("StringForNumber", "contact:\n  friction: abc\n", "contact.friction", 11),
    appended("QuotedNumber", "contact:\n  friction: \"0.5\"\n", "contact.friction", 11),
    appended("FloatForInt", "grains:\n  count: 400.5\n", "grains.count", 11),
    appended("ExponentForInt", "dem:\n  max_steps: 1e4\n", "dem.max_steps", 11),
    appended("MapForScalar", "contact:\n  friction: {a: 1}\n", "contact.friction", 11),
    appended("SequenceForScalar", "dem:\n  max_steps: [1, 2]\n", "dem.max_steps", 11),
    appended("ScalarForSection", "dem: 5\n", "dem", 10),
    appended("AboveClosedRange", "contact:\n  friction: 10.5\n", "contact.friction", 11),
    {"AtOpenLowerBound", minimal_with("final_axial_strain: 0.05", "final_axial_strain: 0"),
     "loading.final_axial_strain", 9},
    appended("AtOpenUpperBound", "dem:\n  local_damping: 1.0\n", "dem.local_damping", 11),
    appended("NegativeSeed", "grains:\n  seed: -1\n", "grains.seed", 11),
    appended("TooFewGrains", "grains:\n  count: 1\n", "grains.count", 11),
    appended("HugeInteger", "grains:\n  count: 99999999999\n", "grains.count", 11),
    appended("NotANumber", "contact:\n  stiffness_level: .nan\n", "contact.stiffness_level", 11),
    appended("Infinite", "solver:\n  residual_atol: .inf\n", "solver.residual_atol", 11),
    {"UnknownTestKind", minimal_with("test: compression", "test: shear"), "loading.test", 7},
    appended("UnknownTangentKind", "tangent:\n  kind: analytic\n", "tangent.kind", 11),
    appended("UnknownDemSolver", "dem:\n  solver: newton\n", "dem.solver", 11),
    appended("ZeroImplicitIterations", "dem:\n  implicit_max_iterations: 0\n",
             "dem.implicit_max_iterations", 11),
    appended("ZeroImplicitSubstep", "dem:\n  implicit_substep: 0\n", "dem.implicit_substep", 11),
    appended("NegativeAvalancheWindows", "dem:\n  avalanche_windows: -1\n", "dem.avalanche_windows",
             11),
    appended("NumberForBool", "output:\n  vtk: 2\n", "output.vtk", 11),
    appended("NoValue", "contact:\n  friction:\n", "contact.friction", 11),
    appended("MinAboveInitialIncrement", "solver:\n  min_increment: 0.01\n", "solver.min_increment",
             11),
    appended("InitialAboveDefaultMax", "solver:\n  initial_increment: 0.01\n",
             "solver.initial_increment", 11),
    appended("MaxBelowInitial", "solver:\n  initial_increment: 0.002\n  max_increment: 0.001\n",
             "solver.max_increment", 12),
    // correction_rtol 0 and max_rupture_passes 0 given: the defaults are 1e-3 and 20.
    appended("CorrectionAcceptanceWithoutTest",
             "solver:\n  correction_rtol: 0\n  acceptance: correction\n", "solver.correction_rtol",
             11),
    appended("UnknownAcceptance", "solver:\n  acceptance: residual\n", "solver.acceptance", 11),
    appended("OvershootWithoutRupturePasses",
             "solver:\n  max_rupture_passes: 0\n  rupture_overshoot: 0.2\n",
             "solver.rupture_overshoot", 12),
    appended("NegativeOvershoot", "solver:\n  max_rupture_passes: 5\n  rupture_overshoot: -0.1\n",
             "solver.rupture_overshoot", 12),
    appended("OvershootAtIteratesWithoutOvershoot", "solver:\n  overshoot_at_iterates: true\n",
             "solver.overshoot_at_iterates", 11),
    appended("ReuseOfANumericalTangent",
             "tangent:\n  kind: numerical\n  reuse_while_status_holds: true\n",
             "tangent.reuse_while_status_holds", 12),
    appended("NegativeStagnationWindow", "solver:\n  stagnation_window: -1\n",
             "solver.stagnation_window", 11),
    appended("NegativeCorrectionTolerance", "solver:\n  correction_rtol: -1e-3\n",
             "solver.correction_rtol", 11),
    appended("UnknownPathControl", "path:\n  control: arc_length\n", "path.control", 11),
    appended("GaugeWithoutItsLines", "path:\n  control: gauge\n", "path.control", 11),
    appended("GaugeOffTheNodeLines",
             "path:\n  control: gauge\n  gauge_bottom: 0.001\n  gauge_top: 0.01\n",
             "path.gauge_bottom", 12),
    appended("GaugeAboveTheSpecimen", "path:\n  control: gauge\n  gauge_top: 0.03\n",
             "path.gauge_top", 12),
    appended("PathMinAboveMax", "path:\n  min_increment: 0.01\n", "path.min_increment", 11),
    appended("ElementOutsideMesh", "localisation:\n  element: [2, 0]\n", "localisation.element",
             11),
    appended("ElementNotAPair", "localisation:\n  element: [1]\n", "localisation.element", 11),
    appended("ElementNegative", "localisation:\n  element: [0, -1]\n", "localisation.element", 11),
    appended("BlockPastTheMesh", "localisation:\n  element: [1, 0]\n  block: [2, 1]\n",
             "localisation.block", 12),
    appended("EmptyBlock", "localisation:\n  block: [1, 0]\n", "localisation.block", 11),
    appended("BlockBeyondTheIntegers",
             "localisation:\n  element: [1, 0]\n  block: [2147483647, 1]\n", "localisation.block",
             12),
    appended("DuplicateKey", "contact:\n  friction: 0.5\n  friction: 0.6\n", "contact.friction",
             12),
    appended("EmptyName", "name: \"\"\n", "name", 10),
    appended("MapForName", "name: {a: 1}\n", "name", 10),
    appended("NameWithSlash", "name: ../elsewhere\n", "name", 10),
    appended("NameLongerThanAFolderName", "name: " + std::string(256, 'a') + "\n", "name", 10),
    appended("NotUtf8", "name: caf\xe9\n", "", 10),
    appended("NestedDeeperThanYamlCppAllows",
             "parallel: " + std::string(3000, '[') + std::string(3000, ']') + "\n", "", 10),
    appended("ZeroTimeStepFactor", "dem:\n  time_step_factor: 0\n", "dem.time_step_factor", 11),
    appended("BondFactorAboveOne", "localisation:\n  bond_strength_factor: 1.5\n",
             "localisation.bond_strength_factor", 11),
    appended("NegativePressure", "preparation:\n  pressure: -1\n", "preparation.pressure", 11),
    appended("SyntaxError", "contact: [\n", "", 11),
    {"EmptyDocument", "", "", 0},
    {"CommentsOnly", "# nothing here\n", "", 0},
    {"SequenceDocument", "- 1\n- 2\n", "", 1},
    {"TwoDocuments", kMinimalScene + "---\n" + kMinimalScene, "", 0},
};

class SceneRejection : public ::testing::TestWithParam<Malformed> {};

TEST_P(SceneRejection, NamesKeyAndLine) {
  const Malformed& m = GetParam();
  try {
    load_scene_text(m.text);
    FAIL() << "accepted: " << m.text;
  } catch (const SceneError& e) {
    EXPECT_EQ(e.key(), m.key) << e.what();
    EXPECT_EQ(e.line(), m.line) << e.what();
    const std::string located = m.line > 0 ? "<text>:" + std::to_string(m.line) + ": " : "<text>: ";
    EXPECT_EQ(std::string(e.what()).rfind(located + (m.key.empty() ? "" : m.key + ": "), 0), 0u)
        << e.what();
  }
}

INSTANTIATE_TEST_SUITE_P(Malformed, SceneRejection, ::testing::ValuesIn(kCases),
                         [](const auto& info) { return info.param.label; });

/// The message of the error `text` raises.
std::string message_of(const std::string& text) {
  try {
    load_scene_text(text);
  } catch (const SceneError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(SceneRejectionHint, SuggestsTheClosestSibling) {
  EXPECT_EQ(message_of(kMinimalScene + "contact:\n  fricton: 0.5\n"),
            "<text>:11: contact.fricton: unknown key; did you mean contact.friction?");
}

TEST(SceneRejectionHint, SuggestsTheKeyOfAnotherSection) {
  EXPECT_EQ(message_of(kMinimalScene + "dem:\n  friction: 0.5\n"),
            "<text>:11: dem.friction: unknown key; did you mean contact.friction?");
  EXPECT_EQ(message_of(kMinimalScene + "seed: 3\n"),
            "<text>:10: seed: unknown key; did you mean grains.seed?");
}

TEST(SceneRejectionHint, NoHintForAStrangeKey) {
  EXPECT_EQ(message_of(kMinimalScene + "contact:\n  zzzzzz: 0.5\n"),
            "<text>:11: contact.zzzzzz: unknown key");
}

TEST(SceneRejectionHint, ALongValueIsQuotedByItsStartAndLength) {
  // A value of 10⁵ characters makes a message of one short line.
  EXPECT_EQ(message_of(kMinimalScene + "contact:\n  friction: " + std::string(100000, 'x') + "\n"),
            "<text>:11: contact.friction: expected a number, got '" + std::string(60, 'x') +
                "... (100000 characters)'");
}

TEST(SceneRejectionFile, UnreadableFileIsNamed) {
  const std::string path = ::testing::TempDir() + "no-such-scene.yaml";
  try {
    load_scene_file(path);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(e.source(), path);
    EXPECT_NE(std::string(e.what()).find("cannot read the scene file"), std::string::npos);
  }
}

TEST(SceneRejectionFile, FileErrorsNameTheFile) {
  const std::string path = ::testing::TempDir() + "bad-friction.yaml";
  std::ofstream(path) << kMinimalScene << "contact:\n  friction: -1\n";
  try {
    load_scene_file(path);
    FAIL();
  } catch (const SceneError& e) {
    EXPECT_EQ(std::string(e.what()), path + ":11: contact.friction: must be in [0, 10], got -1");
  }
}

}  // namespace
}  // namespace csm::config
