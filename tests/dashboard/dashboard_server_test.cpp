// The HTTP side on loopback, with a FleetLink on a private DDS domain that no service joins:
// the refusals, the token, the limits.
#include "dashboard/dashboard_server.hpp"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <httplib.h>
#include <sys/socket.h>
#include <unistd.h>

#include <thread>

namespace saycan::dashboard {
namespace {

constexpr dds_domainid_t kDomain = 142;
const std::string kToken = "0123456789abcdef0123456789abcdef";

const sim::Scene& kitchen() {
  static const sim::Scene scene = sim::Scene::load(std::string(SAYCAN_MODELS_DIR) + "/scenes/kitchen.json");
  return scene;
}

class DashboardServerTest : public ::testing::Test {
 protected:
  DashboardServerTest() : fleet_(kDomain, std::nullopt, kitchen(), events_), server_(fleet_, events_, kToken) {
    port_ = server_.bind({"127.0.0.1", 0});
    serving_ = std::thread([this] { server_.serve(); });
  }
  ~DashboardServerTest() override {
    for (const int fd : streams_) ::close(fd);
    server_.stop();
    serving_.join();
  }

  httplib::Client client() const {
    httplib::Client c("127.0.0.1", port_);
    c.set_read_timeout(5);
    return c;
  }
  static std::string error_of(const httplib::Result& r) { return nlohmann::json::parse(r->body).at("error"); }

  // A raw connection that asks for the event stream and keeps it open; the status it got.
  int open_stream() {
    const int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<std::uint16_t>(port_));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) != 0) return -1;
    const std::string request = "GET /api/events HTTP/1.1\r\nHost: 127.0.0.1\r\n\r\n";
    if (::write(fd, request.data(), request.size()) != static_cast<ssize_t>(request.size())) return -1;
    char buffer[64] = {};
    if (::read(fd, buffer, 12) < 12) return -1;
    streams_.push_back(fd);
    return std::atoi(buffer + 9);
  }

  EventStream events_{kMaxEventClients, kMaxQueuedEventBytes};
  FleetLink fleet_;
  DashboardServer server_;
  int port_ = 0;
  std::thread serving_;
  std::vector<int> streams_;
};

TEST_F(DashboardServerTest, ServesThePageItsFilesAndTheRobots) {
  auto c = client();
  const auto page = c.Get("/");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  EXPECT_NE(page->body.find("<script src=\"/dashboard.js\""), std::string::npos);
  EXPECT_NE(page->get_header_value("Content-Security-Policy").find("default-src 'self'"), std::string::npos);
  EXPECT_EQ(c.Get("/dashboard.js")->status, 200);
  EXPECT_NE(c.Get("/score_bars.css")->body.find("table.scores"), std::string::npos);
  EXPECT_EQ(c.Get("/api/robots")->body, "{\"robots\":[]}");
}

TEST_F(DashboardServerTest, WritesNeedTheToken) {
  auto c = client();
  auto r = c.Post("/api/robots/a/instructions", R"({"text": "x"})", "application/json");
  EXPECT_EQ(r->status, 401);
  EXPECT_EQ(error_of(r), "writes need Authorization: Bearer TOKEN");
  c.set_bearer_token_auth(kToken + "0");
  EXPECT_EQ(c.Post("/api/requests/x/cancel")->status, 401);
  c.set_bearer_token_auth(kToken);
  r = c.Post("/api/robots/a/instructions", R"({"text": "x"})", "application/json");
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(error_of(r), "no service of robot 'a' is on the domain");
}

TEST_F(DashboardServerTest, RefusesBadInputSayingWhyAndKeepsServing) {
  auto c = client();
  c.set_bearer_token_auth(kToken);
  auto r = c.Post("/api/robots/a/instructions", "{\"text\": ", "application/json");
  EXPECT_EQ(r->status, 400);
  EXPECT_EQ(error_of(r), "the body is not JSON");
  r = c.Post("/api/robots/a/instructions", std::string(kMaxBodyBytes + 1, ' '), "application/json");
  EXPECT_EQ(r->status, 413);
  EXPECT_EQ(error_of(r), "the body is over 16384 bytes");
  r = c.Get("/no/such/page");
  EXPECT_EQ(r->status, 404);
  EXPECT_EQ(error_of(r), "no such page or API");
  EXPECT_EQ(c.Get("/requests/nope/report")->status, 404);
  EXPECT_EQ(c.Post("/api/requests/nope/cancel")->status, 404);
  EXPECT_EQ(c.Get("/api/robots")->status, 200);
}

TEST_F(DashboardServerTest, AnswersOnlyLoopbackHostNames) {
  auto c = client();
  EXPECT_EQ(c.Get("/api/robots", {{"Host", "localhost:1"}})->status, 200);
  EXPECT_EQ(c.Get("/api/robots", {{"Host", "[::1]:1"}})->status, 200);
  const auto r = c.Get("/api/robots", {{"Host", "attacker.example"}});
  EXPECT_EQ(r->status, 421);
}

TEST_F(DashboardServerTest, BoundsTheEventStreams) {
  for (std::size_t i = 0; i < kMaxEventClients; ++i) ASSERT_EQ(open_stream(), 200) << i;
  EXPECT_EQ(open_stream(), 503);
  EXPECT_EQ(client().Get("/api/robots")->status, 200);  // the page and the API still answer
}

}  // namespace
}  // namespace saycan::dashboard
