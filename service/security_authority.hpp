// The issuing side of saycan's DDS Security: `saycan security init DIR` makes an identity CA, a
// permissions CA and the governance they sign; `saycan security add DIR NAME --role ROLE` issues
// NAME a key, a certificate from the identity CA and permissions for its role signed by the
// permissions CA (service/security_documents.hpp says what each role may do). Keys are ECDSA
// P-256; the documents are S/MIME (PKCS#7, detached, text), as `openssl smime -sign -text`
// writes them and Cyclone DDS's access control plugin reads them.
#pragma once

#include "service/security_documents.hpp"

#include <chrono>
#include <filesystem>
#include <string>

namespace saycan::service {

// Refuses a directory that holds a CA already (the identities it issued would be orphaned).
void init_authority(const std::filesystem::path& dir, std::chrono::days valid);

struct IdentityRequest {
  std::string name;  // 1 to 64 letters, digits, '-', '_' or '.'
  Role role = Role::observer;
  std::string robot_id;  // the service role's robot
  bool cancel_any = false;
  // The certificate's and the permissions' validity.
  std::chrono::system_clock::time_point not_before, not_after;
};

// Throws std::invalid_argument naming what is wrong with the request, std::runtime_error when a
// CA file cannot be read or a file written. Issuing a name again replaces its files.
void add_identity(const std::filesystem::path& dir, const IdentityRequest& request);

// Why `name` cannot name an identity, or "".
std::string identity_name_problem(const std::string& name);

}  // namespace saycan::service
