// The scenario parser (sim/scenario): parseScenario on YAML text. Its contract: a valid
// Scenario or a ScenarioError naming the problem; any other exception is a finding.
#include <cstddef>
#include <cstdint>
#include <string>

#include "sim/scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    (void)sgraphs::sim::parseScenario(text, "fuzz");
  } catch (const sgraphs::sim::ScenarioError&) {
  }
  return 0;
}
