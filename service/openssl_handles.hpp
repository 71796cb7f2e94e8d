// OpenSSL objects owned by unique_ptr, freed with their own free function, and OpenSSL's
// error queue as the text of an exception.
#pragma once

#include <openssl/bio.h>
#include <openssl/evp.h>
#include <openssl/pkcs7.h>
#include <openssl/x509.h>
#include <openssl/x509_vfy.h>

#include <filesystem>
#include <memory>
#include <string>

namespace saycan::service::openssl {

template <class T, void (*Free)(T*)> struct Deleter {
  void operator()(T* p) const { Free(p); }
};

inline void free_bio(BIO* b) { BIO_free_all(b); }

using Bio = std::unique_ptr<BIO, Deleter<BIO, free_bio>>;
using Key = std::unique_ptr<EVP_PKEY, Deleter<EVP_PKEY, EVP_PKEY_free>>;
using Certificate = std::unique_ptr<X509, Deleter<X509, X509_free>>;
using Pkcs7 = std::unique_ptr<PKCS7, Deleter<PKCS7, PKCS7_free>>;
using Store = std::unique_ptr<X509_STORE, Deleter<X509_STORE, X509_STORE_free>>;
using StoreContext = std::unique_ptr<X509_STORE_CTX, Deleter<X509_STORE_CTX, X509_STORE_CTX_free>>;

// A file of at most 1 MiB (a PEM or S/MIME file) in a memory BIO. Throws std::runtime_error
// "no WHAT PATH" when there is no such file.
Bio read_file(const std::filesystem::path& file, const char* what);

// The PEM certificate or private key a file holds; throws std::runtime_error when it holds none.
Certificate read_certificate(const std::filesystem::path& file, const char* what);
Key read_key(const std::filesystem::path& file, const char* what);

// "WHAT: OpenSSL's reasons", emptying its error queue.
std::string error_text(const std::string& what);
// Throws std::runtime_error(error_text(what)) unless `ok`.
void require(bool ok, const std::string& what);

}  // namespace saycan::service::openssl
