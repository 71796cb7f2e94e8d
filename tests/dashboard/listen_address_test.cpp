#include "dashboard/listen_address.hpp"

#include <gtest/gtest.h>

namespace saycan::dashboard {
namespace {

TEST(ListenAddress, ParsesHostsAndPorts) {
  EXPECT_EQ(parse_listen_address("127.0.0.1:8080").port, 8080);
  EXPECT_EQ(parse_listen_address("[::1]:0").host, "::1");
  EXPECT_EQ(parse_listen_address("localhost:65535").port, 65535);
  EXPECT_TRUE(parse_listen_address("127.3.2.1:1").loopback());
  EXPECT_TRUE(parse_listen_address("[::1]:80").loopback());
  EXPECT_FALSE(parse_listen_address("0.0.0.0:80").loopback());
  EXPECT_FALSE(parse_listen_address("192.168.1.4:80").loopback());
  EXPECT_FALSE(parse_listen_address("[::]:80").loopback());
}

TEST(ListenAddress, RefusesWhatIsNotHostColonPort) {
  for (const char* bad : {"8080", "127.0.0.1", "127.0.0.1:", "127.0.0.1:65536", "127.0.0.1:-1", "127.0.0.1:99999999999",
                          "host:80", "[::1:80", "[zz]:80", "127.0.0.1:8o"}) {
    EXPECT_THROW(parse_listen_address(bad), std::invalid_argument) << bad;
  }
}

}  // namespace
}  // namespace saycan::dashboard
