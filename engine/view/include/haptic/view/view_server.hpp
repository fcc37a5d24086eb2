#pragma once
// The view's HTTP and WebSocket server (docs/view.md), on a thread of its
// own. It reads its source at the display rate and never touches the servo
// thread except through what the source does (a ServoChannel).
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>

#include <boost/config.hpp>

#include "haptic/view/view_source.hpp"

namespace haptic::view {

struct ViewAddress {
  std::string host = "127.0.0.1";
  std::uint16_t port = 8080;  // 0: any free port (tests)
};

// "PORT", "HOST:PORT" or "[IPV6]:PORT". Throws Error naming the text.
BOOST_SYMBOL_VISIBLE ViewAddress parse_view_address(const std::string& text, const std::string& option);

struct ViewOptions {
  double display_rate_hz = 60.0;
  double slow_client_timeout_s = 5.0;  // a write pending this long drops the page
  std::filesystem::path assets;        // the page's files (default_assets_dir())
};

// Where the page's files are: $HAPTIC_VIEW_ASSETS, the build tree, or the
// install prefix's share/haptic/view. Throws Error listing what it tried.
BOOST_SYMBOL_VISIBLE std::filesystem::path default_assets_dir();

class BOOST_SYMBOL_VISIBLE ViewServer {
 public:
  // Binds and listens at once (throws Error naming the address on failure);
  // serving starts with start().
  ViewServer(ViewSource& source, const ViewAddress& address, ViewOptions options = {});
  ~ViewServer();
  ViewServer(const ViewServer&) = delete;
  ViewServer& operator=(const ViewServer&) = delete;

  void start();
  // Closes every connection and joins the thread. Idempotent.
  void stop();
  std::uint16_t port() const;
  // Pages dropped because they stopped reading (any thread).
  std::size_t slow_pages_dropped() const;
  std::string url() const;  // http://HOST:PORT/

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace haptic::view
