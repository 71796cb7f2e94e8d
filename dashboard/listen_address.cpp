#include "dashboard/listen_address.hpp"

#include <arpa/inet.h>

#include <stdexcept>

namespace saycan::dashboard {
namespace {

bool is_ipv4(const std::string& host) {
  in_addr address{};
  return inet_pton(AF_INET, host.c_str(), &address) == 1;
}

bool is_ipv6(const std::string& host) {
  in6_addr address{};
  return inet_pton(AF_INET6, host.c_str(), &address) == 1;
}

}  // namespace

bool ListenAddress::loopback() const {
  if (host == "localhost" || host == "::1") return true;
  in_addr address{};
  return inet_pton(AF_INET, host.c_str(), &address) == 1 && (ntohl(address.s_addr) >> 24) == 127;
}

ListenAddress parse_listen_address(const std::string& text) {
  const auto colon = text.rfind(':');
  if (colon == std::string::npos) throw std::invalid_argument("--listen '" + text + "' is not HOST:PORT");
  ListenAddress out;
  out.host = text.substr(0, colon);
  const std::string port = text.substr(colon + 1);
  if (out.host.size() >= 2 && out.host.front() == '[' && out.host.back() == ']') {
    out.host = out.host.substr(1, out.host.size() - 2);
    if (!is_ipv6(out.host))
      throw std::invalid_argument("--listen '" + text + "': '" + out.host + "' is not an IPv6 address");
  } else if (out.host != "localhost" && !is_ipv4(out.host)) {
    throw std::invalid_argument("--listen '" + text + "': '" + out.host +
                                "' is not an IPv4 address, [IPv6] or localhost");
  }
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoi(port) > 65535) {
    throw std::invalid_argument("--listen '" + text + "': the port must be a number from 0 to 65535");
  }
  out.port = std::stoi(port);
  return out;
}

}  // namespace saycan::dashboard
