// saycan security init / add: the CAs, the governance and the identities of a secured domain
// (service/security_authority.hpp does the issuing).
#include "cli/cli.hpp"
#include "service/security_authority.hpp"
#include "service/security_files.hpp"

#include <iostream>
#include <stdexcept>

namespace saycan::cli {
namespace {

const Option kDaysOption = {"days", "N", "how long it is valid, from now (default 365)"};

std::chrono::days days_of(const Args& args) { return std::chrono::days(args.integer_or("days", 365, 1, 36500)); }

int run_init(const Args& args) {
  if (args.positional().size() != 1) throw UsageError("give the directory to hold the CAs");
  const std::filesystem::path dir = args.positional().front();
  try {
    service::init_authority(dir, days_of(args));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());
  }
  std::cout << "identity CA " << service::security_files::identity_ca(dir).string() << ", permissions CA "
            << service::security_files::permissions_ca(dir).string() << ", governance "
            << service::security_files::governance(dir).string() << "\n";
  return 0;
}

int run_add(const Args& args) {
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
  std::cout << request.name << ": " << service::role_name(request.role)
            << (request.cancel_any ? " with cancel-any" : "")
            << (request.robot_id.empty() ? "" : " of robot " + request.robot_id) << "; use --security "
            << (dir / request.name).string() << ", or add "
            << service::security_files::cyclone_config(dir, request.name).string() << " to CYCLONEDDS_URI\n";
  return 0;
}

}  // namespace

Command security_init_command() {
  return {"security init",
          "make the CAs and the signed governance of a secured DDS domain",
          "usage: saycan security init DIR [--days N]\n"
          "\n"
          "Makes an identity CA (identity_ca.pem, .key) and a permissions CA (permissions_ca.pem,\n"
          "key) in DIR, and the domain's governance signed by the permissions CA (governance.p7s):\n"
          "only authenticated participants join, discovery and liveliness are encrypted, instructions\n"
          "and cancels encrypted and signed, the other topics signed, every topic access-controlled.\n"
          "Refuses a DIR that holds a CA already. Keep the .key files to whoever issues identities.\n",
          {kDaysOption},
          run_init};
}

Command security_add_command() {
  return {
      "security add",
      "issue a DDS Security identity and its permissions for one role",
      "usage: saycan security add DIR NAME --role ROLE [--robot-id ID] [--cancel-any] [--days N]\n"
      "\n"
      "Issues NAME a key (NAME.key), a certificate from DIR's identity CA (NAME.pem, subject\n"
      "CN=NAME,O=saycan) and permissions signed by DIR's permissions CA (NAME.permissions.p7s).\n"
      "A saycan command joins with it by `saycan send --security DIR/NAME`; NAME.xml holds it as a\n"
      "Cyclone DDS configuration, for any DDS program: CYCLONEDDS_URI=\"...,file://DIR/NAME.xml\".\n"
      "Issuing a name again replaces it.\n",
      {
          {"role", "ROLE",
           "service: a robot's service, which writes status, score tables, skills, world and owner for --robot-id's "
           "robot only and reads instructions and cancels; operator: writes instructions and cancels, reads every "
           "robot's state; observer: reads every robot's state, writes nothing"},
          {"robot-id", "ID", "the service's robot id (required for --role service)"},
          {"cancel-any", "", "an operator that may cancel any request, not only its own"},
          kDaysOption,
      },
      run_add};
}

}  // namespace saycan::cli
