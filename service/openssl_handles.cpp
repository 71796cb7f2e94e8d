#include "service/openssl_handles.hpp"

#include "sim/regular_file.hpp"

#include <openssl/err.h>
#include <openssl/pem.h>

#include <stdexcept>

namespace saycan::service::openssl {

std::string error_text(const std::string& what) {
  std::string text = what;
  const char* separator = ": ";
  while (const unsigned long code = ERR_get_error()) {
    char reason[256];
    ERR_error_string_n(code, reason, sizeof reason);
    text += separator;
    text += reason;
    separator = "; ";
  }
  return text;
}

Bio read_file(const std::filesystem::path& file, const char* what) {
  if (!std::filesystem::exists(file)) throw std::runtime_error(std::string("no ") + what + " " + file.string());
  const auto text = sim::read_regular_file(file, 1 << 20, what);
  Bio in(BIO_new(BIO_s_mem()));
  require(in && BIO_write(in.get(), text.data(), static_cast<int>(text.size())) == static_cast<int>(text.size()),
          "cannot read " + file.string());
  return in;
}

Certificate read_certificate(const std::filesystem::path& file, const char* what) {
  Certificate certificate(PEM_read_bio_X509(read_file(file, what).get(), nullptr, nullptr, nullptr));
  require(certificate != nullptr, file.string() + " holds no PEM certificate");
  return certificate;
}

Key read_key(const std::filesystem::path& file, const char* what) {
  Key key(PEM_read_bio_PrivateKey(read_file(file, what).get(), nullptr, nullptr, nullptr));
  require(key != nullptr, file.string() + " holds no PEM private key");
  return key;
}

void require(bool ok, const std::string& what) {
  if (!ok) throw std::runtime_error(error_text(what));
}

}  // namespace saycan::service::openssl
