#include "haptic/view/view_server.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <deque>
#include <fstream>
#include <sstream>
#include <thread>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

#include "haptic/errors.hpp"
#include "haptic/view/messages.hpp"

namespace haptic::view {

ViewSource::~ViewSource() = default;

namespace {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;
using Clock = std::chrono::steady_clock;

constexpr std::size_t kMaxRequestBytes = 64 * 1024;   // a page never sends more
constexpr std::size_t kMaxQueuedMessages = 256;       // replies and results a page has not read
constexpr std::size_t kMaxPages = 32;                 // WebSockets open at once

// "127.0.0.1:8080", "[::1]:8080", "localhost:8080": an address, never a name
// a DNS server chose (see DNS rebinding).
bool host_allowed(std::string_view host) {
  if (host.empty()) return true;  // HTTP/1.0 clients, curl without a Host
  std::string name(host);
  if (name.front() == '[') {
    const auto close = name.find(']');
    if (close == std::string::npos) return false;
    name = name.substr(1, close - 1);
  } else if (const auto colon = name.rfind(':'); colon != std::string::npos) {
    name.resize(colon);
  }
  if (name == "localhost") return true;
  boost::system::error_code ec;
  asio::ip::make_address(name, ec);
  return !ec;
}

// Strings from plugins or files may hold invalid UTF-8: replace, never throw.
std::string text(const nlohmann::json& j) { return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace); }

const char* content_type(const std::filesystem::path& file) {
  const std::string ext = file.extension().string();
  if (ext == ".html") return "text/html; charset=utf-8";
  if (ext == ".js" || ext == ".mjs") return "text/javascript; charset=utf-8";
  if (ext == ".css") return "text/css; charset=utf-8";
  if (ext == ".json") return "application/json";
  if (ext == ".png") return "image/png";
  if (ext == ".svg") return "image/svg+xml";
  return "application/octet-stream";
}

bool read_file(const std::filesystem::path& file, std::string& out) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  std::ostringstream s;
  s << in.rdbuf();
  out = std::move(s).str();
  return true;
}

// Asset paths are plain relative names: no "..", no hidden files, no odd bytes.
bool safe_relative_path(std::string_view p) {
  if (p.empty() || p.front() == '/') return false;
  for (char c : p)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '/' || c == '.' || c == '_' || c == '-'))
      return false;
  return p.find("..") == std::string_view::npos && p.find("/.") == std::string_view::npos && p.front() != '.';
}

}  // namespace

struct ViewServer::Impl {
  ViewSource& source;
  ViewOptions options;
  ViewAddress address;
  asio::io_context ioc{1};
  tcp::acceptor acceptor{ioc};
  asio::steady_timer timer{ioc};
  asio::steady_timer accept_retry{ioc};
  std::thread thread;
  std::uint16_t bound_port = 0;
  std::atomic<std::size_t> slow_pages_dropped{0};
  Clock::time_point last_frame = Clock::now();
  bool started = false;
  bool stopped = false;

  struct WsSession;
  std::vector<std::weak_ptr<WsSession>> sessions;

  Impl(ViewSource& s, ViewOptions o) : source(s), options(std::move(o)) {}

  // ---- WebSocket ------------------------------------------------------
  struct WsSession : std::enable_shared_from_this<WsSession> {
    Impl& server;
    websocket::stream<beast::tcp_stream> ws;
    beast::flat_buffer buffer;
    std::deque<std::string> queue;  // replies, results, scenes: all delivered, in order
    std::string latest_tick;        // only the newest tick waits: never a backlog of ticks
    bool tick_waiting = false;
    std::string in_flight;
    bool writing = false;
    bool closed = false;
    Clock::time_point write_started;

    WsSession(Impl& s, tcp::socket socket) : server(s), ws(std::move(socket)) {}

    void run(http::request<http::string_body> request) {
      ws.set_option(websocket::stream_base::timeout::suggested(beast::role_type::server));
      ws.read_message_max(kMaxRequestBytes);
      ws.async_accept(request, [self = shared_from_this()](beast::error_code ec) {
        if (ec) return self->close();
        self->server.sessions.push_back(self);
        self->send(text(self->server.source.scene()));
        self->read();
      });
    }

    void read() {
      ws.async_read(buffer, [self = shared_from_this()](beast::error_code ec, std::size_t) {
        if (ec) return self->close();
        self->on_message();
        self->read();
      });
    }

    void on_message() {
      const std::string frame = beast::buffers_to_string(buffer.data());
      buffer.consume(buffer.size());
      std::vector<nlohmann::json> broadcast;
      nlohmann::json answer;
      if (!ws.got_text()) {
        answer = reply(nullptr, false, "binary frames are not taken; send JSON text (docs/view.md)");
      } else {
        nlohmann::json message = nlohmann::json::parse(frame, nullptr, false);
        if (message.is_discarded())
          answer = reply(nullptr, false, "not JSON: " + frame.substr(0, 80));
        else if (!message.is_object() || !message.contains("type") || !message["type"].is_string())
          answer = reply(message, false, "a command is a JSON object with a string \"type\" (docs/view.md)");
        else
          try {
            answer = server.source.command(message, broadcast);
          } catch (const std::exception& e) {
            answer = reply(message, false, e.what());
          } catch (...) {
            answer = reply(message, false, "the command failed with an exception that is not a std::exception");
          }
      }
      send(text(answer));
      for (const auto& m : broadcast) server.broadcast(text(m));
    }

    void send(std::string message) {
      if (closed) return;
      if (queue.size() >= kMaxQueuedMessages) return close();
      queue.push_back(std::move(message));
      flush();
    }

    void send_tick(const std::string& tick) {
      if (closed) return;
      latest_tick = tick;
      tick_waiting = true;
      flush();
    }

    void flush() {
      if (writing || closed) return;
      if (!queue.empty()) {
        in_flight = std::move(queue.front());
        queue.pop_front();
      } else if (tick_waiting) {
        in_flight.swap(latest_tick);
        tick_waiting = false;
      } else {
        return;
      }
      writing = true;
      write_started = Clock::now();
      ws.text(true);
      ws.async_write(asio::buffer(in_flight), [self = shared_from_this()](beast::error_code ec, std::size_t) {
        self->writing = false;
        if (ec) return self->close();
        self->flush();
      });
    }

    bool stuck(Clock::time_point now) const {
      return writing && now - write_started > std::chrono::duration<double>(server.options.slow_client_timeout_s);
    }

    void close() {
      if (closed) return;
      closed = true;
      beast::error_code ignored;
      beast::get_lowest_layer(ws).socket().shutdown(tcp::socket::shutdown_both, ignored);
      beast::get_lowest_layer(ws).socket().close(ignored);
    }
  };

  void broadcast(const std::string& message) {
    for (auto& weak : sessions)
      if (auto s = weak.lock()) s->send(message);
  }

  // ---- HTTP -----------------------------------------------------------
  struct HttpSession : std::enable_shared_from_this<HttpSession> {
    Impl& server;
    beast::tcp_stream stream;
    beast::flat_buffer buffer;
    std::optional<http::request_parser<http::string_body>> parser;
    http::response<http::string_body> response;

    HttpSession(Impl& s, tcp::socket socket) : server(s), stream(std::move(socket)) {}

    void read() {
      parser.emplace();
      parser->body_limit(kMaxRequestBytes);
      parser->header_limit(16 * 1024);
      stream.expires_after(std::chrono::seconds(30));
      http::async_read(stream, buffer, *parser, [self = shared_from_this()](beast::error_code ec, std::size_t) {
        if (ec == http::error::end_of_stream) return self->shutdown();
        if (ec) return self->reject(ec);
        self->on_request(self->parser->release());
      });
    }

    // A malformed request still gets an answer when the stream allows one.
    void reject(beast::error_code ec) {
      if (ec == beast::error::timeout || ec == asio::error::operation_aborted) return shutdown();
      http::request<http::string_body> none;
      answer(none, http::status::bad_request, "application/json",
             text({{"error", "bad request: " + ec.message()}}), false);
    }

    void on_request(http::request<http::string_body> request) {
      // DNS rebinding: a page of another site that resolves its own name to
      // this address sends its name as Host. Only addresses and localhost pass.
      const std::string host(request[http::field::host]);
      if (!host_allowed(host))
        return answer(request, http::status::forbidden, "application/json",
                      text({{"error", "Host \"" + host.substr(0, 80) +
                                          "\" refused: reach the view by its IP address or localhost"}}),
                      false);
      if (websocket::is_upgrade(request)) {
        if (request.target() != "/ws")
          return answer(request, http::status::not_found, "application/json",
                        text({{"error", "the WebSocket is at /ws"}}), false);
        // Browsers let any site open a WebSocket to 127.0.0.1: only the
        // view's own page (or a client that is not a browser) may command.
        const auto origin = request.find(http::field::origin);
        if (origin != request.end() && origin->value() != "http://" + host)
          return answer(request, http::status::forbidden, "application/json",
                        text({{"error", "WebSocket from another origin (" +
                                            std::string(origin->value()).substr(0, 80) + ") refused"}}),
                        false);
        if (server.open_pages() >= kMaxPages)
          return answer(request, http::status::service_unavailable, "application/json",
                        text({{"error", "too many pages are open (" + std::to_string(kMaxPages) + ")"}}), false);
        stream.expires_never();
        std::make_shared<WsSession>(server, stream.release_socket())->run(std::move(request));
        return;
      }
      if (request.method() != http::verb::get)
        return answer(request, http::status::method_not_allowed, "application/json",
                      text({{"error", "only GET is served"}}));
      std::string target(request.target());
      if (const auto q = target.find('?'); q != std::string::npos) target.resize(q);
      std::string body;
      try {
        if (target == "/api/scene")
          return answer(request, http::status::ok, "application/json", text(server.source.scene()));
        if (target == "/api/latest")
          return answer(request, http::status::ok, "application/json", text(server.source.tick()));
        if (target.rfind("/api/mesh/", 0) == 0) {
          const std::string n = target.substr(10);
          const bool digits = !n.empty() && n.size() < 9 && n.find_first_not_of("0123456789") == std::string::npos;
          const auto file = digits ? server.source.mesh_file(std::stoul(n)) : std::filesystem::path();
          if (!file.empty() && read_file(file, body))
            return answer(request, http::status::ok, "application/octet-stream", std::move(body));
          return answer(request, http::status::not_found, "application/json",
                        text({{"error", "no mesh for object \"" + n + "\""}}));
        }
      } catch (const std::exception& e) {
        return answer(request, http::status::internal_server_error, "application/json", text({{"error", e.what()}}));
      } catch (...) {
        return answer(request, http::status::internal_server_error, "application/json",
                      text({{"error", "an exception that is not a std::exception"}}));
      }
      const std::string relative = target == "/" ? "index.html" : target.rfind("/static/", 0) == 0 ? target.substr(8) : "";
      if (safe_relative_path(relative) && read_file(server.options.assets / relative, body))
        return answer(request, http::status::ok, content_type(relative), std::move(body));
      answer(request, http::status::not_found, "application/json", text({{"error", "not found: " + target}}));
    }

    void answer(const http::request<http::string_body>& request, http::status status, const char* type,
                std::string body, bool keep_alive = true) {
      response = {};
      response.result(status);
      response.version(request.version() ? request.version() : 11);
      response.set(http::field::server, "haptic-view");
      response.set(http::field::content_type, type);
      response.set(http::field::cache_control, "no-store");
      response.keep_alive(keep_alive && request.keep_alive());
      response.body() = std::move(body);
      response.prepare_payload();
      http::async_write(stream, response, [self = shared_from_this()](beast::error_code ec, std::size_t) {
        if (ec || !self->response.keep_alive()) return self->shutdown();
        self->read();
      });
    }

    void shutdown() {
      beast::error_code ignored;
      stream.socket().shutdown(tcp::socket::shutdown_send, ignored);
    }
  };

  void accept() {
    acceptor.async_accept([this](beast::error_code ec, tcp::socket socket) {
      if (ec == asio::error::operation_aborted || !acceptor.is_open()) return;
      if (ec) {
        // Out of file descriptors, say: wait instead of spinning beside the servo thread.
        accept_retry.expires_after(std::chrono::milliseconds(100));
        accept_retry.async_wait([this](beast::error_code e) {
          if (!e) accept();
        });
        return;
      }
      std::make_shared<HttpSession>(*this, std::move(socket))->read();
      accept();
    });
  }

  std::size_t open_pages() {
    std::erase_if(sessions, [](const std::weak_ptr<WsSession>& w) { return w.expired(); });
    return sessions.size();
  }

  // At the display rate: the source's news to every page, then the latest tick.
  void frame() {
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - last_frame).count();
    last_frame = now;
    std::vector<nlohmann::json> news;
    try {
      source.poll(elapsed, news);
      for (const auto& m : news) broadcast(text(m));
      if (open_pages() == 0) return;
      const std::string tick = text(source.tick());
      for (auto& weak : sessions)
        if (auto s = weak.lock()) {
          if (s->stuck(now)) {
            std::fprintf(stderr, "haptic: view: a page stopped reading for %.1f s; dropped it\n",
                         options.slow_client_timeout_s);
            s->close();
            ++slow_pages_dropped;
          } else {
            s->send_tick(tick);
          }
        }
    } catch (const std::exception& e) {
      std::fprintf(stderr, "haptic: view: %s\n", e.what());
    } catch (...) {
      std::fprintf(stderr, "haptic: view: a frame failed with an exception that is not a std::exception\n");
    }
  }

  void schedule(Clock::time_point at) {
    timer.expires_at(at);
    timer.async_wait([this, at](beast::error_code ec) {
      if (ec || stopped) return;
      frame();
      const auto period = std::chrono::duration_cast<Clock::duration>(
          std::chrono::duration<double>(1.0 / options.display_rate_hz));
      auto next = at + period;
      if (next < Clock::now()) next = Clock::now() + period;  // late: do not burst
      schedule(next);
    });
  }

  void close_all() {
    stopped = true;
    beast::error_code ignored;
    acceptor.close(ignored);
    timer.cancel();
    accept_retry.cancel();
    for (auto& weak : sessions)
      if (auto s = weak.lock()) s->close();
    sessions.clear();
  }
};

ViewAddress parse_view_address(const std::string& text_in, const std::string& option) {
  ViewAddress a;
  std::string port = text_in;
  if (const auto colon = text_in.rfind(':'); colon != std::string::npos) {
    std::string host = text_in.substr(0, colon);
    if (host.size() >= 2 && host.front() == '[' && host.back() == ']') host = host.substr(1, host.size() - 2);
    if (host.empty()) throw Error(option + " \"" + text_in + "\": the host before ':' is empty");
    a.host = host;
    port = text_in.substr(colon + 1);
  }
  if (port.empty() || port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
      std::stoul(port) > 65535)
    throw Error(option + " \"" + text_in + "\": expected [HOST:]PORT with a port from 0 to 65535");
  a.port = static_cast<std::uint16_t>(std::stoul(port));
  return a;
}

std::filesystem::path default_assets_dir() {
  std::vector<std::filesystem::path> tried;
  if (const char* env = std::getenv("HAPTIC_VIEW_ASSETS"); env && *env) tried.emplace_back(env);
#ifdef HAPTIC_VIEW_BUILD_ASSETS
  tried.emplace_back(HAPTIC_VIEW_BUILD_ASSETS);
#endif
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) tried.push_back((exe.parent_path() / ".." / "share" / "haptic" / "view").lexically_normal());
  std::string list;
  for (const auto& dir : tried) {
    if (std::filesystem::exists(dir / "index.html", ec)) return dir;
    list += (list.empty() ? "" : ", ") + dir.string();
  }
  throw Error("view: the page's files are not in " + list +
              " (build the project, or set HAPTIC_VIEW_ASSETS to a directory with index.html)");
}

ViewServer::ViewServer(ViewSource& source, const ViewAddress& address, ViewOptions options)
    : impl_(std::make_unique<Impl>(source, std::move(options))) {
  impl_->address = address;
  const std::string where = address.host + ":" + std::to_string(address.port);
  beast::error_code ec;
  const auto ip = asio::ip::make_address(address.host == "localhost" ? "127.0.0.1" : address.host, ec);
  if (ec) throw Error("view: \"" + address.host + "\" is not an IP address (give 127.0.0.1, 0.0.0.0 or ::1)");
  if (impl_->options.assets.empty()) impl_->options.assets = default_assets_dir();
  if (!(impl_->options.display_rate_hz > 0 && impl_->options.display_rate_hz <= 1000))
    throw Error("view: the display rate must be between 0 and 1000 Hz");
  const tcp::endpoint endpoint(ip, address.port);
  auto& acceptor = impl_->acceptor;
  acceptor.open(endpoint.protocol(), ec);
  if (!ec) acceptor.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acceptor.bind(endpoint, ec);
  if (!ec) acceptor.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) throw Error("view: cannot listen on " + where + ": " + ec.message());
  impl_->bound_port = acceptor.local_endpoint().port();
}

ViewServer::~ViewServer() { stop(); }

void ViewServer::start() {
  if (impl_->started) return;
  impl_->started = true;
  impl_->accept();
  impl_->schedule(Clock::now());
  impl_->thread = std::thread([impl = impl_.get()] {
    for (;;) {
      try {
        impl->ioc.run();
        return;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "haptic: view: %s\n", e.what());
      } catch (...) {
        std::fprintf(stderr, "haptic: view: an exception that is not a std::exception\n");
      }
    }
  });
}

void ViewServer::stop() {
  if (!impl_ || impl_->stopped) return;
  if (impl_->thread.joinable()) {
    asio::post(impl_->ioc, [impl = impl_.get()] {
      impl->close_all();
      impl->ioc.stop();
    });
    impl_->thread.join();
  } else {
    impl_->close_all();
  }
  impl_->stopped = true;
}

std::uint16_t ViewServer::port() const { return impl_->bound_port; }

std::size_t ViewServer::slow_pages_dropped() const { return impl_->slow_pages_dropped.load(); }

std::string ViewServer::url() const {
  const std::string& h = impl_->address.host;
  const bool v6 = h.find(':') != std::string::npos;
  return "http://" + (v6 ? "[" + h + "]" : h) + ":" + std::to_string(port()) + "/";
}

}  // namespace haptic::view
