#pragma once
// A blocking test client of the view server: HTTP GET and a WebSocket that
// reads JSON messages, each with a receive timeout so a broken server fails
// the test instead of hanging it.
#include <sys/socket.h>
#include <sys/time.h>

#include <chrono>
#include <functional>
#include <string>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <nlohmann/json.hpp>

namespace haptic::test {

namespace asio = boost::asio;
namespace beast = boost::beast;
using tcp = asio::ip::tcp;

inline void receive_timeout(tcp::socket& s, double seconds) {
  timeval tv{};
  tv.tv_sec = static_cast<long>(seconds);
  tv.tv_usec = static_cast<long>((seconds - static_cast<double>(tv.tv_sec)) * 1e6);
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

struct HttpAnswer {
  unsigned status = 0;
  std::string content_type;
  std::string body;
};

inline HttpAnswer http_get(std::uint16_t port, const std::string& target) {
  asio::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  receive_timeout(socket, 5.0);
  beast::http::request<beast::http::empty_body> request{beast::http::verb::get, target, 11};
  request.set(beast::http::field::host, "127.0.0.1");
  beast::http::write(socket, request);
  beast::flat_buffer buffer;
  beast::http::response<beast::http::string_body> response;
  beast::http::read(socket, buffer, response);
  return {response.result_int(), std::string(response[beast::http::field::content_type]), response.body()};
}

class WsClient {
 public:
  explicit WsClient(std::uint16_t port, std::size_t receive_buffer_bytes = 0) : ws_(ioc_) {
    auto& socket = ws_.next_layer();
    socket.open(tcp::v4());
    if (receive_buffer_bytes) socket.set_option(asio::socket_base::receive_buffer_size(static_cast<int>(receive_buffer_bytes)));
    socket.connect({asio::ip::make_address("127.0.0.1"), port});
    receive_timeout(socket, 5.0);
    ws_.handshake("127.0.0.1", "/ws");
  }
  void send(const std::string& text) {
    ws_.text(true);
    ws_.write(asio::buffer(text));
  }
  void send_binary(const std::string& bytes) {
    ws_.binary(true);
    ws_.write(asio::buffer(bytes));
  }
  nlohmann::json read() {
    beast::flat_buffer buffer;
    ws_.read(buffer);
    return nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
  }
  // Reads until a message satisfies `want` (or `limit_s` of wall time passes: null).
  nlohmann::json read_until(const std::function<bool(const nlohmann::json&)>& want, double limit_s = 5.0) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
    while (std::chrono::steady_clock::now() < until) {
      nlohmann::json m = read();
      if (want(m)) return m;
    }
    return nullptr;
  }
  nlohmann::json reply_to(const nlohmann::json& id) {
    return read_until([&](const nlohmann::json& m) { return m["type"] == "reply" && m["id"] == id; });
  }
  nlohmann::json result_of(const nlohmann::json& id, double limit_s = 5.0) {
    return read_until([&](const nlohmann::json& m) { return m["type"] == "result" && m["id"] == id; }, limit_s);
  }

 private:
  asio::io_context ioc_;
  beast::websocket::stream<tcp::socket> ws_;
};

}  // namespace haptic::test
