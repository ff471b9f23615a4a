// DDS Security for an agent's participant (OMG DDS Security 1.1 builtin plugins, compiled into
// Debian's Fast DDS): PKI-DH authentication, Access-Permissions access control, AES-GCM-GMAC
// crypto. The files are the ones `scripts/make_pki DIR --agents ...` writes; each agent finds its
// own by name. They are checked here before the participant is made, so that a bad file ends the
// start with its path and the reason instead of a participant that silently matches nobody.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace sgraphs::dds {

struct SecurityConfig {
  bool enabled = false;     // off: a plain participant (any participant on the domain matches)
  std::string dir;          // the make_pki directory; the paths below default to its layout
  std::string identity_ca;     // default DIR/ca/identity_ca.pem
  std::string permissions_ca;  // default DIR/ca/permissions_ca.pem
  std::string governance;      // default DIR/governance.p7s
  std::string certificate;     // default DIR/<name>/cert.pem
  std::string private_key;     // default DIR/<name>/key.pem
  std::string permissions;     // default DIR/<name>/permissions.p7s
};

struct SecurityFiles {
  std::string identity_ca, permissions_ca, governance, certificate, private_key, permissions;
};

// The files of participant `name`, with every default filled in (no file is read).
SecurityFiles securityFiles(const SecurityConfig& config, const std::string& name);

// Reads and checks them: each file exists and parses; the certificate is signed by the identity
// CA and valid now; the private key belongs to the certificate; governance and permissions are
// S/MIME documents signed by the permissions CA; the permissions grant the certificate's subject
// and are valid now. Returns "" when all hold, else "FILE: reason" for the first that does not.
std::string checkSecurityFiles(const SecurityFiles& files);

// The participant properties that switch the builtin plugins on with these files.
std::vector<std::pair<std::string, std::string>> securityProperties(const SecurityFiles& files);

}  // namespace sgraphs::dds
