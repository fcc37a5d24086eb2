#pragma once
// A blocking test client of the view server: HTTP GET and a WebSocket that
// reads JSON messages, each with a receive timeout so a broken server fails
// the test instead of hanging it. Boost.Beast stays in view_client.cpp: the
// tests that include this compile without it.
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include <nlohmann/json.hpp>

namespace haptic::test {

struct HttpAnswer {
  unsigned status = 0;
  std::string content_type;
  std::string body;
};

HttpAnswer http_get(std::uint16_t port, const std::string& target);
// Writes `bytes` to a fresh connection and returns the first read's answer
// (at most `limit` bytes): for requests no HTTP client would send.
std::string raw_exchange(std::uint16_t port, const std::string& bytes, std::size_t limit = 256);

class WsClient {
 public:
  explicit WsClient(std::uint16_t port, std::size_t receive_buffer_bytes = 0);
  ~WsClient();
  void send(const std::string& text);
  void send_binary(const std::string& bytes);
  nlohmann::json read();
  // Reads until a message satisfies `want` (or `limit_s` of wall time passes: null).
  nlohmann::json read_until(const std::function<bool(const nlohmann::json&)>& want, double limit_s = 5.0);
  nlohmann::json reply_to(const nlohmann::json& id);
  nlohmann::json result_of(const nlohmann::json& id, double limit_s = 5.0);

 private:
  struct Connection;
  std::unique_ptr<Connection> connection_;
};

}  // namespace haptic::test
