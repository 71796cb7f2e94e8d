// saycan security init / add: the CAs, the governance and the identities of a secured domain
// (service/security_authority.hpp does the issuing).
#include "cli/cli.hpp"
#include "service/security_authority.hpp"
#include "service/security_files.hpp"

#include <iostream>
#include <stdexcept>

namespace saycan::cli {
namespace {

constexpr const char* kDaysHelp = "  --days N   how long it is valid, from now (default 365)\n";

std::chrono::days days_of(const Args& args) { return std::chrono::days(args.integer_or("days", 365, 1, 36500)); }

int run_init(const std::vector<std::string>& words) {
  const Args args(words, {}, {"days"});
  if (args.positional().size() != 1) throw UsageError("give the directory to hold the CAs");
  const std::filesystem::path dir = args.positional().front();
  try {
    service::init_authority(dir, days_of(args));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::cout << "identity CA " << service::security_files::identity_ca(dir).string() << ", permissions CA "
            << service::security_files::permissions_ca(dir).string() << ", governance " << service::security_files::governance(dir).string() << "\n";
  return 0;
}

int run_add(const std::vector<std::string>& words) {
  const Args args(words, {"cancel-any"}, {"role", "robot-id", "days"});
  if (args.positional().size() != 2) throw UsageError("give the CA directory and the identity's name");
  const auto role = args.value("role");
  if (!role) throw UsageError("--role is required: service, operator or observer");
  const std::filesystem::path dir = args.positional()[0];
  service::IdentityRequest request;
  request.name = args.positional()[1];
  request.robot_id = args.value_or("robot-id", "");
  request.cancel_any = args.flag("cancel-any");
  request.not_before = std::chrono::system_clock::now() - std::chrono::minutes(5);
  request.not_after = std::chrono::system_clock::now() + days_of(args);
  try {
    request.role = service::parse_role(*role);
    service::add_identity(dir, request);
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::cout << request.name << ": " << service::role_name(request.role) << (request.cancel_any ? " with cancel-any" : "")
            << (request.robot_id.empty() ? "" : " of robot " + request.robot_id) << "; use --security " << (dir / request.name).string() << ", or add "
            << service::security_files::cyclone_config(dir, request.name).string() << " to CYCLONEDDS_URI\n";
  return 0;
}

}  // namespace

Command security_init_command() {
  return {"security init", "make the CAs and the signed governance of a secured DDS domain",
          std::string("usage: saycan security init DIR [--days N]\n"
                      "\n"
                      "Makes an identity CA (identity_ca.pem, .key) and a permissions CA (permissions_ca.pem,\n"
                      "key) in DIR, and the domain's governance signed by the permissions CA (governance.p7s):\n"
                      "only authenticated participants join, discovery and liveliness are encrypted, instructions\n"
                      "and cancels encrypted and signed, the other topics signed, every topic access-controlled.\n"
                      "Refuses a DIR that holds a CA already. Keep the .key files to whoever issues identities.\n"
                      "\n") +
              kDaysHelp,
          run_init};
}

Command security_add_command() {
  return {"security add", "issue a DDS Security identity and its permissions for one role",
          std::string("usage: saycan security add DIR NAME --role ROLE [--robot-id ID] [--cancel-any] [--days N]\n"
                      "\n"
                      "Issues NAME a key (NAME.key), a certificate from DIR's identity CA (NAME.pem, subject\n"
                      "CN=NAME,O=saycan) and permissions signed by DIR's permissions CA (NAME.permissions.p7s).\n"
                      "A saycan command joins with it by --security DIR/NAME; NAME.xml holds it as a Cyclone DDS\n"
                      "configuration, for any DDS program: CYCLONEDDS_URI=\"...,file://DIR/NAME.xml\". Issuing a\n"
                      "name again replaces it.\n"
                      "\n"
                      "  --role service    a robot's service: writes status, score tables, skills, world and owner\n"
                      "                    for --robot-id's robot only; reads instructions and cancels\n"
                      "  --role operator   writes instructions and cancels, reads every robot's state\n"
                      "  --role observer   reads every robot's state, writes nothing\n"
                      "  --robot-id ID     the service's robot id (required for --role service)\n"
                      "  --cancel-any      an operator that may cancel any request, not only its own\n") +
              kDaysHelp,
          run_add};
}

}  // namespace saycan::cli
