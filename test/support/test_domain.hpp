// The DDS domain a test runs on. By default the domain the test names; with
// SGRAPHS_TEST_DOMAINS=LO-HI set (e.g. by a run that shares the host with other runs), the test's
// domain folded into that range: LO + domain mod (HI - LO + 1). Tests run one at a time within a
// run, so two tests that fold onto the same domain never overlap. Tests only.
#pragma once

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace sgraphs::test {

inline int testDomain(int domain) {
  const char* range = std::getenv("SGRAPHS_TEST_DOMAINS");
  if (range == nullptr || *range == '\0') return domain;
  int lo = 0, hi = 0;
  char tail = '\0';
  if (std::sscanf(range, "%d-%d%c", &lo, &hi, &tail) != 2 || lo < 0 || hi < lo || hi > 232) {
    throw std::invalid_argument("SGRAPHS_TEST_DOMAINS: '" + std::string(range) +
                                "' is not a range LO-HI of DDS domains within [0, 232]");
  }
  return lo + domain % (hi - lo + 1);
}

}  // namespace sgraphs::test
