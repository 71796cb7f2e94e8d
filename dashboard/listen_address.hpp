// Where the dashboard listens: `--listen HOST:PORT`, parsed strictly.
#pragma once

#include <string>

namespace saycan::dashboard {

struct ListenAddress {
  std::string host;  // an IPv4 address, "localhost", or an IPv6 one without its brackets
  int port = 8080;   // 0: any free port
  // Whether only this machine can reach it (127.0.0.0/8, ::1, localhost).
  bool loopback() const;
};

// "127.0.0.1:8080", "[::1]:8080", "0.0.0.0:0", "localhost:9000". Throws
// std::invalid_argument naming what is wrong.
ListenAddress parse_listen_address(const std::string& text);

}  // namespace saycan::dashboard
