// Inputs found by fuzz/fuzz_scenario: each is rejected with a ScenarioError naming where,
// never another exception out of parseScenario.
#include "sim/scenario.hpp"

#include <gtest/gtest.h>

#include <fstream>
#include <iterator>
#include <string>

namespace sgraphs::sim {
namespace {

std::string regression(const std::string& name) {
  std::ifstream in(std::string(SGRAPHS_SOURCE_DIR) + "/fuzz/regressions/fuzz_scenario/" + name);
  return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
}

std::string errorOf(const std::string& text) {
  try {
    (void)parseScenario(text, "fuzz");
  } catch (const ScenarioError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioFuzzRegression, NonScalarKeyIsAScenarioError) {
  const std::string text = regression("sequence_key");  // building: {? [seed] : 1}
  ASSERT_FALSE(text.empty());
  const std::string error = errorOf(text);
  EXPECT_NE(error.find("building: a key must be a plain name"), std::string::npos) << error;
}

TEST(ScenarioFuzzRegression, NonScalarTopLevelKeyIsAScenarioError) {
  const std::string error = errorOf("{[a]: 1}");
  EXPECT_NE(error.find("top level: a key must be a plain name"), std::string::npos) << error;
}

}  // namespace
}  // namespace sgraphs::sim
