#include "service/security_identity.hpp"

#include "service/openssl_handles.hpp"
#include "service/security_authority.hpp"
#include "service/security_files.hpp"

#include <dds/security/dds_security_api_defs.h>
#include <openssl/pem.h>

#include <stdexcept>

namespace saycan::service {
namespace {

namespace files = security_files;
using std::filesystem::path;

std::string time_text(const ASN1_TIME* time) {
  openssl::Bio out(BIO_new(BIO_s_mem()));
  ASN1_TIME_print(out.get(), time);
  char* data = nullptr;
  const long size = BIO_get_mem_data(out.get(), &data);
  return std::string(data, static_cast<std::size_t>(size));
}

openssl::Store store_of(X509* ca) {
  openssl::Store store(X509_STORE_new());
  openssl::require(store && X509_STORE_add_cert(store.get(), ca) == 1, "cannot set up certificate verification");
  return store;
}

void check_certificate(const path& file, X509* certificate, X509* ca, const path& ca_file) {
  if (X509_cmp_current_time(X509_get0_notAfter(certificate)) < 0) {
    throw std::runtime_error("the certificate " + file.string() + " expired on " +
                             time_text(X509_get0_notAfter(certificate)));
  }
  if (X509_cmp_current_time(X509_get0_notBefore(certificate)) > 0) {
    throw std::runtime_error("the certificate " + file.string() + " is not valid before " +
                             time_text(X509_get0_notBefore(certificate)));
  }
  const auto store = store_of(ca);
  openssl::StoreContext context(X509_STORE_CTX_new());
  openssl::require(context && X509_STORE_CTX_init(context.get(), store.get(), certificate, nullptr) == 1,
                   "cannot set up certificate verification");
  if (X509_verify_cert(context.get()) != 1) {
    throw std::runtime_error("the certificate " + file.string() + " is not signed by the identity CA " +
                             ca_file.string() + ": " +
                             X509_verify_cert_error_string(X509_STORE_CTX_get_error(context.get())));
  }
}

void check_key(const path& file, X509* certificate, const path& certificate_file) {
  const auto key = openssl::read_key(file, "private key");
  if (X509_check_private_key(certificate, key.get()) != 1) {
    throw std::runtime_error("the key " + file.string() + " is not the key of the certificate " +
                             certificate_file.string());
  }
}

// The way Cyclone's access control reads a signed document: S/MIME, verified as text against
// the permissions CA.
void check_signed(const path& file, const char* what, X509* ca, const path& ca_file) {
  const auto in = openssl::read_file(file, what);
  BIO* content = nullptr;
  openssl::Pkcs7 signature(SMIME_read_PKCS7(in.get(), &content));
  const openssl::Bio owned_content(content);
  openssl::require(signature != nullptr, file.string() + " is not an S/MIME signed document");
  const auto store = store_of(ca);
  if (PKCS7_verify(signature.get(), nullptr, store.get(), content, nullptr, PKCS7_TEXT) != 1) {
    throw std::runtime_error(openssl::error_text("the " + std::string(what) + " " + file.string() +
                                                 " is not signed by the permissions CA " + ca_file.string()));
  }
}

std::string file_uri(const path& file) { return "file:" + std::filesystem::absolute(file).string(); }

path plugin(const char* library) {
  const auto file = path(kSecurityPluginDir) / library;
  if (!std::filesystem::exists(file))
    throw std::runtime_error("the DDS Security plugin " + file.string() +
                             " is missing (Debian package libddsc0debian)");
  return file;
}

}  // namespace

SecurityIdentity SecurityIdentity::parse(const std::string& dir_name) {
  const path given(dir_name);
  const auto name = given.filename().string();
  if (name.empty())
    throw std::invalid_argument("--security expects DIR/NAME, an identity made by saycan security add, got '" +
                                dir_name + "'");
  if (const auto problem = identity_name_problem(name); !problem.empty())
    throw std::invalid_argument("--security " + dir_name + ": " + problem);
  return {given.has_parent_path() ? given.parent_path() : path("."), name};
}

dds::Qos participant_qos(const std::optional<SecurityIdentity>& identity) {
  dds::Qos qos;
  if (!identity) return qos;
  const auto& dir = identity->dir;
  const auto& name = identity->name;
  const auto identity_ca = openssl::read_certificate(files::identity_ca(dir), "identity CA");
  const auto permissions_ca = openssl::read_certificate(files::permissions_ca(dir), "permissions CA");
  const auto certificate = openssl::read_certificate(files::certificate(dir, name), "identity certificate");
  check_certificate(files::certificate(dir, name), certificate.get(), identity_ca.get(), files::identity_ca(dir));
  check_key(files::key(dir, name), certificate.get(), files::certificate(dir, name));
  check_signed(files::governance(dir), "governance", permissions_ca.get(), files::permissions_ca(dir));
  check_signed(files::permissions(dir, name), "permissions", permissions_ca.get(), files::permissions_ca(dir));

  qos.property(DDS_SEC_PROP_AUTH_LIBRARY_PATH, plugin("libdds_security_auth.so").string())
      .property(DDS_SEC_PROP_AUTH_LIBRARY_INIT, "init_authentication")
      .property(DDS_SEC_PROP_AUTH_LIBRARY_FINALIZE, "finalize_authentication")
      .property(DDS_SEC_PROP_CRYPTO_LIBRARY_PATH, plugin("libdds_security_crypto.so").string())
      .property(DDS_SEC_PROP_CRYPTO_LIBRARY_INIT, "init_crypto")
      .property(DDS_SEC_PROP_CRYPTO_LIBRARY_FINALIZE, "finalize_crypto")
      .property(DDS_SEC_PROP_ACCESS_LIBRARY_PATH, plugin("libdds_security_ac.so").string())
      .property(DDS_SEC_PROP_ACCESS_LIBRARY_INIT, "init_access_control")
      .property(DDS_SEC_PROP_ACCESS_LIBRARY_FINALIZE, "finalize_access_control")
      .property(DDS_SEC_PROP_AUTH_IDENTITY_CA, file_uri(files::identity_ca(dir)))
      .property(DDS_SEC_PROP_AUTH_IDENTITY_CERT, file_uri(files::certificate(dir, name)))
      .property(DDS_SEC_PROP_AUTH_PRIV_KEY, file_uri(files::key(dir, name)))
      .property(DDS_SEC_PROP_ACCESS_PERMISSIONS_CA, file_uri(files::permissions_ca(dir)))
      .property(DDS_SEC_PROP_ACCESS_GOVERNANCE, file_uri(files::governance(dir)))
      .property(DDS_SEC_PROP_ACCESS_PERMISSIONS, file_uri(files::permissions(dir, name)));
  return qos;
}

std::string cyclone_config_xml(const SecurityIdentity& identity) {
  const auto& dir = identity.dir;
  const auto& name = identity.name;
  const auto library = [](const char* file, const char* init, const char* finalize) {
    return "<Library path=\"" + plugin(file).string() + "\" initFunction=\"" + init + "\" finalizeFunction=\"" +
           finalize + "\"/>";
  };
  return "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
         "<!-- The DDS Security identity " +
         name +
         " (saycan security add): add this file to CYCLONEDDS_URI. -->\n"
         "<CycloneDDS xmlns=\"https://cdds.io/config\">\n"
         "  <Domain id=\"any\">\n"
         "    <Security>\n"
         "      <Authentication>\n"
         "        " +
         library("libdds_security_auth.so", "init_authentication", "finalize_authentication") +
         "\n"
         "        <IdentityCA>" +
         file_uri(files::identity_ca(dir)) +
         "</IdentityCA>\n"
         "        <IdentityCertificate>" +
         file_uri(files::certificate(dir, name)) +
         "</IdentityCertificate>\n"
         "        <PrivateKey>" +
         file_uri(files::key(dir, name)) +
         "</PrivateKey>\n"
         "      </Authentication>\n"
         "      <Cryptographic>\n"
         "        " +
         library("libdds_security_crypto.so", "init_crypto", "finalize_crypto") +
         "\n"
         "      </Cryptographic>\n"
         "      <AccessControl>\n"
         "        " +
         library("libdds_security_ac.so", "init_access_control", "finalize_access_control") +
         "\n"
         "        <PermissionsCA>" +
         file_uri(files::permissions_ca(dir)) +
         "</PermissionsCA>\n"
         "        <Governance>" +
         file_uri(files::governance(dir)) +
         "</Governance>\n"
         "        <Permissions>" +
         file_uri(files::permissions(dir, name)) +
         "</Permissions>\n"
         "      </AccessControl>\n"
         "    </Security>\n"
         "  </Domain>\n"
         "</CycloneDDS>\n";
}

}  // namespace saycan::service
