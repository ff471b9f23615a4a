// dds.interfaces entries are checked against this host's interfaces: an address that no
// interface has, or an unknown name, is refused with the entry in the message.
#include "common/dds/participant.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>
#include <vector>

namespace sgraphs::dds {
namespace {

std::string errorOf(const std::vector<std::string>& interfaces) {
  try {
    resolveInterfaces(interfaces);
  } catch (const std::runtime_error& e) {
    return e.what();
  }
  return "";
}

TEST(ResolveInterfaces, LoopbackAddressAndNameResolve) {
  EXPECT_EQ(resolveInterfaces({"127.0.0.1"}), std::vector<std::string>{"127.0.0.1"});
  EXPECT_EQ(resolveInterfaces({"lo"}), std::vector<std::string>{"127.0.0.1"});
}

TEST(ResolveInterfaces, AddressOfNoInterfaceIsRefusedByAddress) {
  // 198.18.250.250 (benchmarking range) is on no interface of a test host.
  const auto error = errorOf({"127.0.0.1", "198.18.250.250"});
  EXPECT_NE(error.find("'198.18.250.250'"), std::string::npos) << error;
  EXPECT_NE(error.find("not an address of any interface"), std::string::npos) << error;
}

TEST(ResolveInterfaces, UnknownInterfaceNameIsRefusedByName) {
  const auto error = errorOf({"sgt-no-such-if"});
  EXPECT_NE(error.find("'sgt-no-such-if'"), std::string::npos) << error;
}

TEST(ResolveInterfaces, EmptyListIsRefused) {
  EXPECT_NE(errorOf({}).find("empty"), std::string::npos);
}

}  // namespace
}  // namespace sgraphs::dds
