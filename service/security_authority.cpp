#include "service/security_authority.hpp"

#include "service/openssl_handles.hpp"
#include "service/plain_name.hpp"
#include "service/security_files.hpp"
#include "service/security_identity.hpp"
#include "sim/binary_io.hpp"

#include <openssl/ec.h>
#include <openssl/pem.h>
#include <openssl/rand.h>
#include <openssl/x509v3.h>

#include <cerrno>
#include <stdexcept>

#include <fcntl.h>
#include <unistd.h>

namespace saycan::service {
namespace {

namespace files = security_files;
using std::filesystem::path;

struct Authority {
  openssl::Certificate certificate;
  openssl::Key key;
};

openssl::Key new_key() {
  openssl::Key key(EVP_EC_gen("P-256"));
  openssl::require(key != nullptr, "cannot make an ECDSA P-256 key");
  return key;
}

void add_extension(X509* certificate, X509* issuer, int nid, const char* value) {
  X509V3_CTX context;
  X509V3_set_ctx_nodb(&context);
  X509V3_set_ctx(&context, issuer, certificate, nullptr, nullptr, 0);
  X509_EXTENSION* extension = X509V3_EXT_conf_nid(nullptr, &context, nid, value);
  openssl::require(extension != nullptr && X509_add_ext(certificate, extension, -1) == 1,
                   std::string("cannot add the extension ") + value);
  X509_EXTENSION_free(extension);
}

// A certificate for `common_name`'s `key`, signed by `issuer` (itself when there is none).
openssl::Certificate make_certificate(const std::string& common_name, EVP_PKEY* key, const Authority* issuer,
                                      std::chrono::system_clock::time_point not_before,
                                      std::chrono::system_clock::time_point not_after) {
  openssl::Certificate certificate(X509_new());
  openssl::require(certificate != nullptr, "cannot make a certificate");
  X509* x = certificate.get();
  std::uint64_t serial = 0;
  openssl::require(RAND_bytes(reinterpret_cast<unsigned char*>(&serial), sizeof serial) == 1,
                   "cannot draw a serial number");
  X509_NAME* name = X509_get_subject_name(x);
  const bool named =
      X509_set_version(x, 2) == 1 && ASN1_INTEGER_set_uint64(X509_get_serialNumber(x), serial >> 1) == 1 &&
      X509_NAME_add_entry_by_txt(name, "CN", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>(common_name.c_str()),
                                 -1, -1, 0) == 1 &&
      X509_NAME_add_entry_by_txt(name, "O", MBSTRING_UTF8, reinterpret_cast<const unsigned char*>("saycan"), -1, -1,
                                 0) == 1 &&
      X509_set_issuer_name(x, issuer ? X509_get_subject_name(issuer->certificate.get()) : name) == 1 &&
      ASN1_TIME_set(X509_getm_notBefore(x), std::chrono::system_clock::to_time_t(not_before)) != nullptr &&
      ASN1_TIME_set(X509_getm_notAfter(x), std::chrono::system_clock::to_time_t(not_after)) != nullptr &&
      X509_set_pubkey(x, key) == 1;
  openssl::require(named, "cannot fill in the certificate of " + common_name);
  X509* signer = issuer ? issuer->certificate.get() : x;
  if (issuer) {
    add_extension(x, signer, NID_basic_constraints, "critical,CA:FALSE");
    add_extension(x, signer, NID_key_usage, "critical,digitalSignature,keyAgreement");
  } else {
    add_extension(x, signer, NID_basic_constraints, "critical,CA:TRUE");
    add_extension(x, signer, NID_key_usage, "critical,keyCertSign,cRLSign,digitalSignature");
  }
  openssl::require(X509_sign(x, issuer ? issuer->key.get() : key, EVP_sha256()) > 0,
                   "cannot sign the certificate of " + common_name);
  return certificate;
}

std::string bio_text(BIO* bio) {
  char* data = nullptr;
  const long size = BIO_get_mem_data(bio, &data);
  return std::string(data, static_cast<std::size_t>(size));
}

void write_text(const path& file, const std::string& text) {
  sim::write_file_atomically(file, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
}

void write_certificate(const path& file, X509* certificate) {
  openssl::Bio out(BIO_new(BIO_s_mem()));
  openssl::require(out && PEM_write_bio_X509(out.get(), certificate) == 1, "cannot encode " + file.string());
  write_text(file, bio_text(out.get()));
}

// Readable by its owner only from the moment it exists.
void write_key(const path& file, EVP_PKEY* key) {
  openssl::Bio out(BIO_new(BIO_s_mem()));
  openssl::require(out && PEM_write_bio_PrivateKey(out.get(), key, nullptr, nullptr, 0, nullptr, nullptr) == 1,
                   "cannot encode " + file.string());
  const auto text = bio_text(out.get());
  std::filesystem::remove(file);
  const int fd = ::open(file.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) throw std::runtime_error("cannot write " + file.string() + ": " + sim::errno_text(errno));
  try {
    sim::write_all(fd, reinterpret_cast<const std::uint8_t*>(text.data()), text.size());
  } catch (...) {
    ::close(fd);
    throw;
  }
  if (::close(fd) != 0) throw std::runtime_error("cannot write " + file.string() + ": " + sim::errno_text(errno));
}

// `document` signed as `openssl smime -sign -text` signs it: detached, with a text/plain part.
void write_signed(const path& file, const std::string& document, const Authority& signer) {
  constexpr int flags = PKCS7_DETACHED | PKCS7_TEXT | PKCS7_STREAM;
  openssl::Bio in(BIO_new_mem_buf(document.data(), static_cast<int>(document.size())));
  openssl::Pkcs7 signature(PKCS7_sign(signer.certificate.get(), signer.key.get(), nullptr, in.get(), flags));
  openssl::Bio out(BIO_new(BIO_s_mem()));
  openssl::require(in && signature && out && SMIME_write_PKCS7(out.get(), signature.get(), in.get(), flags) == 1,
                   "cannot sign " + file.string());
  write_text(file, bio_text(out.get()));
}

Authority read_authority(const path& certificate_file, const path& key_file, const char* what) {
  Authority ca;
  ca.certificate = openssl::read_certificate(certificate_file, what);
  ca.key = openssl::read_key(key_file, what);
  openssl::require(X509_check_private_key(ca.certificate.get(), ca.key.get()) == 1,
                   key_file.string() + " is not the key of " + certificate_file.string());
  return ca;
}

Authority make_authority(const std::string& common_name, std::chrono::days valid) {
  const auto now = std::chrono::system_clock::now();
  Authority ca{nullptr, new_key()};
  ca.certificate = make_certificate(common_name, ca.key.get(), nullptr, now - std::chrono::minutes(5), now + valid);
  return ca;
}

}  // namespace

std::string identity_name_problem(const std::string& name) {
  return is_plain_name(name) ? "" : std::string("an identity's name is ") + kPlainNameRule + ", not '" + name + "'";
}

void init_authority(const path& dir, std::chrono::days valid) {
  if (std::filesystem::exists(files::identity_ca(dir)) || std::filesystem::exists(files::permissions_ca(dir))) {
    throw std::invalid_argument(dir.string() +
                                " holds a CA already; the identities it issued would no longer be trusted");
  }
  std::filesystem::create_directories(dir);
  const auto identity = make_authority("saycan identity CA", valid);
  const auto permissions = make_authority("saycan permissions CA", valid);
  write_key(files::identity_ca_key(dir), identity.key.get());
  write_certificate(files::identity_ca(dir), identity.certificate.get());
  write_key(files::permissions_ca_key(dir), permissions.key.get());
  write_certificate(files::permissions_ca(dir), permissions.certificate.get());
  write_signed(files::governance(dir), governance_xml(), permissions);
}

void add_identity(const path& dir, const IdentityRequest& request) {
  if (const auto problem = identity_name_problem(request.name); !problem.empty()) throw std::invalid_argument(problem);
  if (request.role == Role::service && !is_plain_name(request.robot_id)) {
    throw std::invalid_argument(std::string("a service identity needs its robot id: ") + kPlainNameRule + ", not '" +
                                request.robot_id + "'");
  }
  if (request.role != Role::service && !request.robot_id.empty())
    throw std::invalid_argument("only a service identity has a robot id");
  if (request.cancel_any && request.role != Role::operator_)
    throw std::invalid_argument("only an operator may hold cancel-any");
  if (request.not_after <= request.not_before) throw std::invalid_argument("the validity ends before it begins");
  const auto identity_ca = read_authority(files::identity_ca(dir), files::identity_ca_key(dir), "identity CA");
  const auto permissions_ca =
      read_authority(files::permissions_ca(dir), files::permissions_ca_key(dir), "permissions CA");

  const auto key = new_key();
  const auto certificate =
      make_certificate(request.name, key.get(), &identity_ca, request.not_before, request.not_after);
  const Grant grant{files::subject(request.name), request.role,       request.robot_id,
                    request.cancel_any,           request.not_before, request.not_after};
  write_key(files::key(dir, request.name), key.get());
  write_certificate(files::certificate(dir, request.name), certificate.get());
  write_signed(files::permissions(dir, request.name), permissions_xml(grant), permissions_ca);
  write_text(files::cyclone_config(dir, request.name), cyclone_config_xml({dir, request.name}));
}

}  // namespace saycan::service
