#include "dashboard/dashboard_server.hpp"

#include "dashboard/access_token.hpp"
#include "dashboard/instruction_body.hpp"
#include "dashboard/web_assets.hpp"
#include "planner/score_bars.hpp"
#include "service/message_json.hpp"

#include <httplib.h>

#include <stdexcept>

namespace saycan::dashboard {
namespace {

using namespace std::chrono_literals;

// An event stream holds a thread while open: enough more for the page and the API beside them.
constexpr std::size_t kThreads = kMaxEventClients + 6;
constexpr auto kKeepAlive = 15s;
// Only the page's own files, nothing from elsewhere; its bars set their widths inline.
constexpr const char* kContentPolicy =
    "default-src 'self'; img-src 'self' data:; style-src 'self' 'unsafe-inline'; frame-ancestors 'none'; form-action "
    "'self'";

void reply(httplib::Response& res, int status, const nlohmann::json& body) {
  res.status = status;
  res.set_content(service::dumped(body, -1), "application/json");
}

void fail(httplib::Response& res, int status, const std::string& message) { reply(res, status, {{"error", message}}); }

// "127.0.0.1:8080", "localhost", "[::1]:8080": the Host header's name part.
bool loopback_host(const std::string& host) {
  std::string name = host;
  if (!name.empty() && name.front() == '[') {
    name = name.substr(1, name.find(']') == std::string::npos ? std::string::npos : name.find(']') - 1);
  } else if (const auto colon = name.find(':'); colon != std::string::npos) {
    name = name.substr(0, colon);
  }
  return ListenAddress{name, 0}.loopback();
}

std::string error_text(int status) {
  switch (status) {
    case 400: return "the request is malformed";
    case 404: return "no such page or API";
    case 405: return "that method is not allowed here";
    case 413: return "the body is over " + std::to_string(kMaxBodyBytes) + " bytes";
    case 414: return "the URI is too long";
    default: return "HTTP " + std::to_string(status);
  }
}

}  // namespace

DashboardServer::DashboardServer(FleetLink& fleet, EventStream& events, std::string token)
    : fleet_(fleet), events_(events), token_(std::move(token)), server_(std::make_unique<httplib::Server>()) {
  server_->new_task_queue = [] { return new httplib::ThreadPool(kThreads); };
  server_->set_payload_max_length(kMaxBodyBytes);
  route();
}

DashboardServer::~DashboardServer() = default;

int DashboardServer::bind(const ListenAddress& address) {
  loopback_only_ = address.loopback();
  const int port = address.port == 0 ? server_->bind_to_any_port(address.host)
                                     : (server_->bind_to_port(address.host, address.port) ? address.port : -1);
  if (port < 0) throw std::runtime_error("cannot listen on " + address.host + ":" + std::to_string(address.port));
  return port;
}

void DashboardServer::serve() { server_->listen_after_bind(); }

void DashboardServer::stop() {
  events_.close();
  server_->stop();
}

void DashboardServer::route() {
  auto& s = *server_;
  s.set_pre_routing_handler([this](const httplib::Request& req, httplib::Response& res) {
    if (loopback_only_ && !loopback_host(req.get_header_value("Host"))) {
      fail(res, 421, "this dashboard answers only requests to a loopback host name");
      return httplib::Server::HandlerResponse::Handled;
    }
    res.set_header("Content-Security-Policy", kContentPolicy);
    res.set_header("X-Content-Type-Options", "nosniff");
    res.set_header("Referrer-Policy", "no-referrer");
    return httplib::Server::HandlerResponse::Unhandled;
  });
  // httplib's own refusals (an unknown path, a body over the limit) carry no body: say why.
  s.set_error_handler([](const httplib::Request&, httplib::Response& res) {
    if (res.body.empty()) fail(res, res.status, error_text(res.status));
  });
  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr error) {
    try {
      std::rethrow_exception(error);
    } catch (const std::exception& e) {
      fail(res, 500, e.what());
    }
  });

  for (const auto& asset : web_assets()) {
    s.Get(std::string(asset.path), [&asset](const httplib::Request&, httplib::Response& res) {
      res.set_content(asset.body.data(), asset.body.size(), std::string(asset.content_type));
      res.set_header("Cache-Control", "no-cache");
    });
  }
  // The score tables' style is the report's own.
  s.Get("/score_bars.css", [](const httplib::Request&, httplib::Response& res) {
    res.set_content(planner::kScoreBarsStyle, "text/css; charset=utf-8");
    res.set_header("Cache-Control", "no-cache");
  });
  s.Get("/api/robots", [this](const httplib::Request&, httplib::Response& res) { reply(res, 200, fleet_.robots()); });
  s.Get("/api/events", [this](const httplib::Request&, httplib::Response& res) {
    auto subscription = fleet_.subscribe();
    if (!subscription)
      return fail(res, 503, "too many event streams are open (" + std::to_string(kMaxEventClients) + ")");
    res.set_header("Cache-Control", "no-store");
    res.set_chunked_content_provider(
        "text/event-stream",
        [subscription](std::size_t, httplib::DataSink& sink) {
          const auto chunk = subscription->next(kKeepAlive);
          if (!chunk) return false;
          return sink.write(chunk->data(), chunk->size());
        },
        [subscription](bool) { subscription->close(); });
  });
  // Ids and robot names may hold any printable character, a '/' too once the path is decoded.
  s.Get(R"(/requests/(.+)/report)", [this](const httplib::Request& req, httplib::Response& res) {
    const auto page = fleet_.report(req.matches[1]);
    if (!page) return fail(res, 404, "no request " + std::string(req.matches[1]).substr(0, 64) + " is known here");
    res.set_content(*page, "text/html; charset=utf-8");
  });
  s.Post(R"(/api/robots/(.+)/instructions)", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authorizes(req.get_header_value("Authorization"), token_))
      return fail(res, 401, "writes need Authorization: Bearer TOKEN");
    InstructionBody body;
    try {
      body = parse_instruction_body(req.body);
    } catch (const std::invalid_argument& e) {
      return fail(res, 400, e.what());
    }
    const std::string robot = req.matches[1];
    std::optional<std::string> id;
    try {
      id = fleet_.send(robot, body);
    } catch (const std::runtime_error& e) {
      return fail(res, 403, e.what());
    }
    if (!id) return fail(res, 404, "no service of robot '" + robot.substr(0, 64) + "' is on the domain");
    reply(res, 202, {{"request_id", *id}, {"robot_id", robot}});
  });
  s.Post(R"(/api/requests/(.+)/cancel)", [this](const httplib::Request& req, httplib::Response& res) {
    if (!authorizes(req.get_header_value("Authorization"), token_))
      return fail(res, 401, "writes need Authorization: Bearer TOKEN");
    const std::string id = req.matches[1];
    if (!fleet_.cancel(id)) return fail(res, 404, "no request " + id.substr(0, 64) + " is known here");
    reply(res, 202, {{"request_id", id}});
  });
}

}  // namespace saycan::dashboard
