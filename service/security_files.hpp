// Where `saycan security init DIR` and `add DIR NAME` put what they make: the two CAs and the
// signed governance once per directory, a key, a certificate and signed permissions per name.
// A participant needs the three public CA files and its own three; the CA keys stay with
// whoever issues identities.
#pragma once

#include <filesystem>
#include <string>

namespace saycan::service::security_files {

using std::filesystem::path;

inline path identity_ca(const path& dir) { return dir / "identity_ca.pem"; }
inline path identity_ca_key(const path& dir) { return dir / "identity_ca.key"; }
inline path permissions_ca(const path& dir) { return dir / "permissions_ca.pem"; }
inline path permissions_ca_key(const path& dir) { return dir / "permissions_ca.key"; }
inline path governance(const path& dir) { return dir / "governance.p7s"; }
inline path certificate(const path& dir, const std::string& name) { return dir / (name + ".pem"); }
inline path key(const path& dir, const std::string& name) { return dir / (name + ".key"); }
inline path permissions(const path& dir, const std::string& name) { return dir / (name + ".permissions.p7s"); }
// The same identity as a Cyclone DDS configuration, for CYCLONEDDS_URI.
inline path cyclone_config(const path& dir, const std::string& name) { return dir / (name + ".xml"); }

// The subject of NAME's certificate, which its permissions grant names.
inline std::string subject(const std::string& name) { return "CN=" + name + ",O=saycan"; }

}  // namespace saycan::service::security_files
