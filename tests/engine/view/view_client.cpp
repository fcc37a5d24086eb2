#include "view_client.hpp"

#include <sys/socket.h>
#include <sys/time.h>

#include <chrono>

#include <boost/asio.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>

namespace haptic::test {

namespace asio = boost::asio;
namespace beast = boost::beast;
using tcp = asio::ip::tcp;

namespace {

void receive_timeout(tcp::socket& s, double seconds) {
  timeval tv{};
  tv.tv_sec = static_cast<long>(seconds);
  tv.tv_usec = static_cast<long>((seconds - static_cast<double>(tv.tv_sec)) * 1e6);
  ::setsockopt(s.native_handle(), SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
}

}  // namespace

HttpAnswer http_get(std::uint16_t port, const std::string& target) {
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

std::string raw_exchange(std::uint16_t port, const std::string& bytes, std::size_t limit) {
  asio::io_context ioc;
  tcp::socket socket(ioc);
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  receive_timeout(socket, 5.0);
  asio::write(socket, asio::buffer(bytes));
  std::string answer(limit, '\0');
  boost::system::error_code ec;
  answer.resize(socket.read_some(asio::buffer(answer), ec));
  return answer;
}

struct WsClient::Connection {
  asio::io_context ioc;
  beast::websocket::stream<tcp::socket> ws{ioc};
};

WsClient::WsClient(std::uint16_t port, std::size_t receive_buffer_bytes) : connection_(std::make_unique<Connection>()) {
  auto& socket = connection_->ws.next_layer();
  socket.open(tcp::v4());
  if (receive_buffer_bytes) socket.set_option(asio::socket_base::receive_buffer_size(static_cast<int>(receive_buffer_bytes)));
  socket.connect({asio::ip::make_address("127.0.0.1"), port});
  receive_timeout(socket, 5.0);
  connection_->ws.handshake("127.0.0.1", "/ws");
}

WsClient::~WsClient() = default;

void WsClient::send(const std::string& text) {
  connection_->ws.text(true);
  connection_->ws.write(asio::buffer(text));
}

void WsClient::send_binary(const std::string& bytes) {
  connection_->ws.binary(true);
  connection_->ws.write(asio::buffer(bytes));
}

nlohmann::json WsClient::read() {
  beast::flat_buffer buffer;
  connection_->ws.read(buffer);
  return nlohmann::json::parse(beast::buffers_to_string(buffer.data()));
}

nlohmann::json WsClient::read_until(const std::function<bool(const nlohmann::json&)>& want, double limit_s) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(limit_s);
  while (std::chrono::steady_clock::now() < until) {
    nlohmann::json m = read();
    if (want(m)) return m;
  }
  return nullptr;
}

nlohmann::json WsClient::reply_to(const nlohmann::json& id) {
  return read_until([&](const nlohmann::json& m) { return m["type"] == "reply" && m["id"] == id; });
}

nlohmann::json WsClient::result_of(const nlohmann::json& id, double limit_s) {
  return read_until([&](const nlohmann::json& m) { return m["type"] == "result" && m["id"] == id; }, limit_s);
}

}  // namespace haptic::test
