// A compaction's options given by name (rdem.compact's keywords): the others keep their
// defaults, and an unknown key, a wrong type or a bad value is an InputError that names the
// caller and the key, not a command-line option.
#include <gtest/gtest.h>

#include <filesystem>

#include "io/input_error.hpp"
#include "run/compaction_options.hpp"

namespace {

rdem::InputError errorOf(const std::string& json, double alpha = 1.0) {
  try {
    const rdem::CompactionOptions o = rdem::CompactionOptions::fromKeywords(json, "rdem.compact()");
    o.toRun(alpha, 1, (std::filesystem::temp_directory_path() / "rdem_keywords_never_made").string());
  } catch (const rdem::InputError& e) {
    return e;
  }
  ADD_FAILURE() << json << " was accepted";
  return rdem::InputError("", 0, "", "");
}

TEST(CompactionKeywords, GivenKeysAreSetAndTheOthersKeepTheirDefaults) {
  const rdem::CompactionOptions o =
      rdem::CompactionOptions::fromKeywords(R"({"np": 40, "shape": "hexapod", "mu": 0.3})", "rdem.compact()");
  EXPECT_EQ(o.np, 40);
  EXPECT_EQ(o.shape.kind, "hexapod");
  EXPECT_EQ(o.mu, 0.3);
  EXPECT_EQ(o.en, rdem::CompactionOptions{}.en);
  EXPECT_EQ(o.stiffnessLevel, rdem::CompactionOptions{}.stiffnessLevel);
}

TEST(CompactionKeywords, AnUnknownKeyIsNamedWithTheKnownOnes) {
  const rdem::InputError e = errorOf(R"({"nparticles": 40})");
  EXPECT_EQ(e.file(), "rdem.compact()");
  EXPECT_EQ(e.key(), "nparticles");
  EXPECT_NE(std::string(e.what()).find("stiffness_level"), std::string::npos) << e.what();
}

TEST(CompactionKeywords, AWrongTypeIsNamed) { EXPECT_EQ(errorOf(R"({"np": "many"})").key(), "np"); }

TEST(CompactionKeywords, BadValuesAreBlamedOnTheKeyword) {
  EXPECT_EQ(std::string(errorOf(R"({"np": 0})").what()), "rdem.compact(): key 'np': must be > 0");
  EXPECT_EQ(errorOf(R"({"dt_fraction": 0.5})").key(), "dt_fraction");
  EXPECT_EQ(errorOf(R"({"shape": "sphere"})", 2.0).key(), "alpha");
  // The shape's own checks (run/shape_options.cpp) are blamed on the keyword too.
  const rdem::InputError shape = errorOf(R"({"shape": "cube", "L": 2.0})");
  EXPECT_EQ(shape.file(), "rdem.compact()");
  EXPECT_EQ(shape.key(), "L");
}

}  // namespace
