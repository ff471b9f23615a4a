#include "common/dds/security.hpp"

#include <openssl/bio.h>
#include <openssl/err.h>
#include <openssl/pem.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <algorithm>
#include <ctime>
#include <filesystem>
#include <memory>
#include <regex>

namespace sgraphs::dds {

namespace {

template <class T, void (*Free)(T*)>
struct Deleter {
  void operator()(T* p) const { Free(p); }
};
using X509Ptr = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using KeyPtr = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using BioPtr = std::unique_ptr<BIO, Deleter<BIO, BIO_free_all>>;
using StorePtr = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreCtxPtr = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;
using Pkcs7Ptr = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;

std::string orDefault(const std::string& value, const std::filesystem::path& fallback) {
  return value.empty() ? fallback.string() : value;
}

// The file, if it can be opened; else why not.
BioPtr openFile(const std::string& path, std::string& error) {
  if (!std::filesystem::is_regular_file(path)) {
    error = path + ": " + (std::filesystem::exists(path) ? "not a regular file" : "missing");
    return nullptr;
  }
  BioPtr bio(BIO_new_file(path.c_str(), "r"));
  if (!bio) error = path + ": cannot be read";
  return bio;
}

X509Ptr readCertificate(const std::string& path, std::string& error) {
  const BioPtr bio = openFile(path, error);
  if (!bio) return nullptr;
  X509Ptr cert(PEM_read_bio_X509(bio.get(), nullptr, nullptr, nullptr));
  if (!cert) error = path + ": not a PEM X.509 certificate";
  return cert;
}

// Why `cert` does not verify against `ca` now ("" when it does).
std::string verifyAgainst(X509* cert, X509* ca) {
  const StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  const StoreCtxPtr ctx(X509_STORE_CTX_new());
  X509_STORE_CTX_init(ctx.get(), store.get(), cert, nullptr);
  if (X509_verify_cert(ctx.get()) == 1) return "";
  const int code = X509_STORE_CTX_get_error(ctx.get());
  if (code == X509_V_ERR_CERT_HAS_EXPIRED) return "expired";
  if (code == X509_V_ERR_CERT_NOT_YET_VALID) return "not valid yet";
  if (code == X509_V_ERR_UNABLE_TO_GET_ISSUER_CERT_LOCALLY || code == X509_V_ERR_CERT_SIGNATURE_FAILURE ||
      code == X509_V_ERR_DEPTH_ZERO_SELF_SIGNED_CERT) {
    return "not signed by the CA";
  }
  return X509_verify_cert_error_string(code);
}

// The signed text of an S/MIME document, if `ca` signed it; else why not.
std::string verifiedContent(const std::string& path, X509* ca, std::string& error) {
  const BioPtr bio = openFile(path, error);
  if (!bio) return "";
  BIO* content = nullptr;
  const Pkcs7Ptr p7(SMIME_read_PKCS7(bio.get(), &content));
  const BioPtr content_owner(content);
  if (!p7) {
    error = path + ": not an S/MIME signed document";
    return "";
  }
  const StorePtr store(X509_STORE_new());
  X509_STORE_add_cert(store.get(), ca);
  const BioPtr out(BIO_new(BIO_s_mem()));
  // The CA signs directly: its own certificate is the trust anchor, whatever its purpose bits.
  if (PKCS7_verify(p7.get(), nullptr, store.get(), content, out.get(), PKCS7_TEXT | PKCS7_NOCHAIN) != 1) {
    ERR_clear_error();
    error = path + ": not signed by the permissions CA";
    return "";
  }
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

// A distinguished name as sorted "KEY=value" pairs, so that order and spacing do not matter.
std::vector<std::string> nameParts(const std::string& dn) {
  std::vector<std::string> parts;
  std::string part;
  auto flush = [&] {
    const auto begin = part.find_first_not_of(' ');
    const auto end = part.find_last_not_of(' ');
    if (begin != std::string::npos) parts.push_back(part.substr(begin, end - begin + 1));
    part.clear();
  };
  for (const char c : dn) (c == ',' || c == '/') ? flush() : void(part += c);
  flush();
  for (auto& p : parts) p.erase(std::remove(p.begin(), p.end(), ' '), p.end());
  std::sort(parts.begin(), parts.end());
  return parts;
}

std::vector<std::string> subjectOf(X509* cert) {
  std::string dn;
  const X509_NAME* name = X509_get_subject_name(cert);
  for (int i = 0; i < X509_NAME_entry_count(name); ++i) {
    const X509_NAME_ENTRY* entry = X509_NAME_get_entry(name, i);
    const int nid = OBJ_obj2nid(X509_NAME_ENTRY_get_object(entry));
    const ASN1_STRING* value = X509_NAME_ENTRY_get_data(entry);
    dn += std::string(dn.empty() ? "" : ",") + OBJ_nid2sn(nid) + "=" +
          std::string(reinterpret_cast<const char*>(ASN1_STRING_get0_data(value)),
                      static_cast<std::size_t>(ASN1_STRING_length(value)));
  }
  return nameParts(dn);
}

std::time_t utcTime(const std::string& text) {
  std::tm tm{};
  if (!strptime(text.c_str(), "%Y-%m-%dT%H:%M:%S", &tm)) return -1;
  return timegm(&tm);
}

// Why the permissions do not grant `subject` now ("" when one grant does).
std::string checkGrant(const std::string& permissions, const std::vector<std::string>& subject) {
  static const std::regex grant_re(R"(<grant[^>]*>([\s\S]*?)</grant>)");
  static const std::regex subject_re(R"(<subject_name>\s*([^<]*?)\s*</subject_name>)");
  static const std::regex before_re(R"(<not_before>\s*([^<]*?)\s*</not_before>)");
  static const std::regex after_re(R"(<not_after>\s*([^<]*?)\s*</not_after>)");
  const std::time_t now = std::time(nullptr);
  bool subject_found = false;
  for (auto it = std::sregex_iterator(permissions.begin(), permissions.end(), grant_re); it != std::sregex_iterator(); ++it) {
    const std::string grant = (*it)[1];
    std::smatch m, before, after;
    if (!std::regex_search(grant, m, subject_re) || nameParts(m[1]) != subject) continue;
    subject_found = true;
    if (!std::regex_search(grant, before, before_re) || !std::regex_search(grant, after, after_re)) {
      return "the grant has no validity";
    }
    if (now < utcTime(before[1])) return "the grant is not valid yet (not_before " + before[1].str() + ")";
    if (now > utcTime(after[1])) return "the grant has expired (not_after " + after[1].str() + ")";
    return "";
  }
  return subject_found ? "" : "subject not permitted: no grant for the certificate's subject";
}

}  // namespace

SecurityFiles securityFiles(const SecurityConfig& config, const std::string& name) {
  const std::filesystem::path dir(config.dir);
  return SecurityFiles{orDefault(config.identity_ca, dir / "ca" / "identity_ca.pem"),
                       orDefault(config.permissions_ca, dir / "ca" / "permissions_ca.pem"),
                       orDefault(config.governance, dir / "governance.p7s"),
                       orDefault(config.certificate, dir / name / "cert.pem"),
                       orDefault(config.private_key, dir / name / "key.pem"),
                       orDefault(config.permissions, dir / name / "permissions.p7s")};
}

std::string checkSecurityFiles(const SecurityFiles& files) {
  std::string error;
  const X509Ptr identity_ca = readCertificate(files.identity_ca, error);
  if (!identity_ca) return error;
  const X509Ptr permissions_ca = readCertificate(files.permissions_ca, error);
  if (!permissions_ca) return error;
  const X509Ptr cert = readCertificate(files.certificate, error);
  if (!cert) return error;
  if (const std::string why = verifyAgainst(cert.get(), identity_ca.get()); !why.empty()) {
    return files.certificate + ": " + why;
  }
  {
    const BioPtr bio = openFile(files.private_key, error);
    if (!bio) return error;
    const KeyPtr key(PEM_read_bio_PrivateKey(bio.get(), nullptr, nullptr, nullptr));
    if (!key) return files.private_key + ": not a PEM private key (or it needs a password)";
    if (X509_check_private_key(cert.get(), key.get()) != 1) {
      ERR_clear_error();
      return files.private_key + ": does not belong to " + files.certificate;
    }
  }
  verifiedContent(files.governance, permissions_ca.get(), error);
  if (!error.empty()) return error;
  const std::string permissions = verifiedContent(files.permissions, permissions_ca.get(), error);
  if (!error.empty()) return error;
  if (const std::string why = checkGrant(permissions, subjectOf(cert.get())); !why.empty()) {
    return files.permissions + ": " + why;
  }
  return "";
}

std::vector<std::pair<std::string, std::string>> securityProperties(const SecurityFiles& files) {
  const auto uri = [](const std::string& path) {
    return "file://" + std::filesystem::absolute(path).lexically_normal().string();
  };
  return {
      {"dds.sec.auth.plugin", "builtin.PKI-DH"},
      {"dds.sec.auth.builtin.PKI-DH.identity_ca", uri(files.identity_ca)},
      {"dds.sec.auth.builtin.PKI-DH.identity_certificate", uri(files.certificate)},
      {"dds.sec.auth.builtin.PKI-DH.private_key", uri(files.private_key)},
      {"dds.sec.access.plugin", "builtin.Access-Permissions"},
      {"dds.sec.access.builtin.Access-Permissions.permissions_ca", uri(files.permissions_ca)},
      {"dds.sec.access.builtin.Access-Permissions.governance", uri(files.governance)},
      {"dds.sec.access.builtin.Access-Permissions.permissions", uri(files.permissions)},
      {"dds.sec.crypto.plugin", "builtin.AES-GCM-GMAC"},
  };
}

}  // namespace sgraphs::dds
