// A participant's DDS Security identity, `--security DIR/NAME`: NAME's key, certificate and
// permissions and DIR's CAs and governance (service/security_files.hpp), given to Cyclone DDS's
// built-in plugins as the participant's dds.sec.* properties, so that each participant of one
// process may have an identity of its own.
//
// The files are checked before DDS sees them, so that a refusal names its cause: a missing
// file, a certificate expired or not yet valid, one not signed by DIR's identity CA, a key that
// is not the certificate's, governance or permissions not signed by DIR's permissions CA. DDS
// checks them again (and refuses to create the participant).
#pragma once

#include "service/dds/qos.hpp"

#include <filesystem>
#include <optional>
#include <string>

namespace saycan::service {

// Where Debian's libddsc0debian installs the plugins.
inline constexpr const char* kSecurityPluginDir = "/usr/lib/x86_64-linux-gnu/libddsc0debian";

struct SecurityIdentity {
  std::filesystem::path dir;
  std::string name;

  // "DIR/NAME"; throws std::invalid_argument when it has no NAME part or a name that is not one.
  static SecurityIdentity parse(const std::string& dir_name);
  std::string text() const { return (dir / name).string(); }
};

// The participant QoS for `identity`: none for no identity (the domain's configuration alone
// decides). Throws std::runtime_error naming the file and what is wrong with it.
dds::Qos participant_qos(const std::optional<SecurityIdentity>& identity);

// The same identity as a Cyclone DDS configuration's <Security> element (`saycan security add`
// writes it to DIR/NAME.xml), for CYCLONEDDS_URI="file://...loopback.xml,file://DIR/NAME.xml":
// then every participant of the process joins with it, a saycan command without --security or
// any other DDS program.
std::string cyclone_config_xml(const SecurityIdentity& identity);

}  // namespace saycan::service
