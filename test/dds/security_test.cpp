// The security files of a fleet, as scripts/make_pki writes them, pass the checks; each kind of
// bad file is refused with its path and the reason.
#include "common/dds/security.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

namespace sgraphs::dds {
namespace {

namespace fs = std::filesystem;

void run(const std::string& command) { ASSERT_EQ(std::system(command.c_str()), 0) << command; }

class SecurityFilesTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    root_ = fs::temp_directory_path() / ("sgraphs_pki_" + std::to_string(::getpid()));
    fs::remove_all(root_);
    const std::string make_pki = std::string(SGRAPHS_SOURCE_DIR) + "/scripts/make_pki ";
    run(make_pki + (root_ / "fleet").string() + " --agents a,b >/dev/null");
    run(make_pki + (root_ / "other").string() + " --agents a >/dev/null");
  }
  static void TearDownTestSuite() { fs::remove_all(root_); }

  static SecurityFiles filesOf(const std::string& name) {
    SecurityConfig config;
    config.enabled = true;
    config.dir = (root_ / "fleet").string();
    return securityFiles(config, name);
  }
  static fs::path root_;
};
fs::path SecurityFilesTest::root_;

TEST_F(SecurityFilesTest, FleetFilesPass) {
  EXPECT_EQ(checkSecurityFiles(filesOf("a")), "");
  EXPECT_EQ(checkSecurityFiles(filesOf("b")), "");
  EXPECT_EQ(checkSecurityFiles(filesOf("monitor")), "");
}

TEST_F(SecurityFilesTest, DefaultsFollowTheMakePkiLayout) {
  const SecurityFiles f = filesOf("a");
  EXPECT_EQ(f.certificate, (root_ / "fleet" / "a" / "cert.pem").string());
  EXPECT_EQ(f.permissions, (root_ / "fleet" / "a" / "permissions.p7s").string());
  EXPECT_EQ(f.identity_ca, (root_ / "fleet" / "ca" / "identity_ca.pem").string());
  const auto props = securityProperties(f);
  ASSERT_EQ(props.size(), 9u);
  EXPECT_EQ(props[0], std::make_pair(std::string("dds.sec.auth.plugin"), std::string("builtin.PKI-DH")));
  EXPECT_EQ(props[2].second, "file://" + f.certificate);
}

TEST_F(SecurityFilesTest, MissingAgentIsNamed) {
  const std::string error = checkSecurityFiles(filesOf("c"));
  EXPECT_EQ(error, filesOf("c").certificate + ": missing");
}

TEST_F(SecurityFilesTest, CertificateOfAnotherCaIsRefused) {
  SecurityFiles f = filesOf("a");
  f.certificate = (root_ / "other" / "a" / "cert.pem").string();
  f.private_key = (root_ / "other" / "a" / "key.pem").string();
  EXPECT_EQ(checkSecurityFiles(f), f.certificate + ": not signed by the CA");
}

TEST_F(SecurityFilesTest, KeyOfAnotherAgentIsRefused) {
  SecurityFiles f = filesOf("a");
  f.private_key = filesOf("b").private_key;
  EXPECT_EQ(checkSecurityFiles(f), f.private_key + ": does not belong to " + f.certificate);
}

TEST_F(SecurityFilesTest, PermissionsSignedByAnotherCaAreRefused) {
  SecurityFiles f = filesOf("a");
  f.permissions = (root_ / "other" / "a" / "permissions.p7s").string();
  EXPECT_EQ(checkSecurityFiles(f), f.permissions + ": not signed by the permissions CA");
}

TEST_F(SecurityFilesTest, PermissionsOfAnotherSubjectAreRefused) {
  SecurityFiles f = filesOf("a");
  f.permissions = filesOf("b").permissions;
  EXPECT_EQ(checkSecurityFiles(f), f.permissions + ": subject not permitted: no grant for the certificate's subject");
}

TEST_F(SecurityFilesTest, ExpiredGrantIsRefused) {
  // The same grant with a validity that ended, signed by the fleet's own permissions CA.
  const fs::path fleet = root_ / "fleet";
  std::ifstream in(fleet / "a" / "permissions.xml");
  std::stringstream text;
  text << in.rdbuf();
  const std::string expired = std::regex_replace(text.str(), std::regex("<not_after>[^<]*</not_after>"),
                                                 "<not_after>2020-01-01T00:00:00</not_after>");
  const fs::path xml = root_ / "expired.xml", p7s = root_ / "expired.p7s";
  std::ofstream(xml) << expired;
  run("openssl smime -sign -text -in " + xml.string() + " -out " + p7s.string() + " -signer " +
      (fleet / "ca" / "permissions_ca.pem").string() + " -inkey " + (fleet / "ca" / "permissions_ca_key.pem").string());
  SecurityFiles f = filesOf("a");
  f.permissions = p7s.string();
  EXPECT_EQ(checkSecurityFiles(f), f.permissions + ": the grant has expired (not_after 2020-01-01T00:00:00)");
}

TEST_F(SecurityFilesTest, GarbageIsNamed) {
  const fs::path junk = root_ / "junk.pem";
  std::ofstream(junk) << "not a certificate\n";
  SecurityFiles f = filesOf("a");
  f.identity_ca = junk.string();
  EXPECT_EQ(checkSecurityFiles(f), junk.string() + ": not a PEM X.509 certificate");
  f = filesOf("a");
  f.governance = junk.string();
  EXPECT_EQ(checkSecurityFiles(f), junk.string() + ": not an S/MIME signed document");
}

}  // namespace
}  // namespace sgraphs::dds
