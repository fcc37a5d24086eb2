// The view's server on a live run, without a browser (docs/view.md): the
// scene and the tick stream at the display rate, commands accepted and
// refused, HTTP, and a page that stops reading. The engine runs the flat
// wall in real time on its own thread, as `haptic run --view` does.
#include <catch2/catch.hpp>

#include <atomic>
#include <fstream>
#include <thread>

#include "haptic/scene_builder.hpp"
#include "haptic/engine.hpp"
#include "haptic/simulator.hpp"
#include "haptic/view/live_source.hpp"
#include "haptic/view/view_server.hpp"
#include "test_paths.hpp"
#include "view_client.hpp"

namespace {

using haptic::test::http_get;
using haptic::test::WsClient;
using nlohmann::json;

// A page directory of its own: the protocol does not need the npm build.
std::filesystem::path test_assets() {
  const auto dir = std::filesystem::temp_directory_path() / "haptic_view_test_assets";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "index.html") << "<!doctype html><title>test page</title>";
  std::ofstream(dir / "page.js") << "export const x = 1;";
  return dir;
}

struct LiveRun {
  // One long repetition: the hand settles on the floor once and stays.
  haptic::Scene scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"), std::vector<std::string>{"duration=60 s"});
  std::unique_ptr<haptic::Engine> engine = haptic::build_engine(scene, haptic::test::registry());
  haptic::Simulator sim{*engine};
  haptic::ServoChannel& channel = sim.channel();
  std::unique_ptr<haptic::view::LiveSource> source;
  std::unique_ptr<haptic::view::ViewServer> server;
  haptic::RunReport report;
  std::atomic<bool> ended{false};
  std::thread servo;

  explicit LiveRun(haptic::view::ViewOptions options = {}) {
    options.assets = test_assets();
    source = std::make_unique<haptic::view::LiveSource>(scene, haptic::test::registry(), channel, *engine);
    server = std::make_unique<haptic::view::ViewServer>(*source, haptic::view::ViewAddress{"127.0.0.1", 0}, options);
    server->start();
    servo = std::thread([this] {
      haptic::RunOptions o;
      o.duration_s = 60.0;
      o.realtime = true;
      o.repeat_every_s = scene.duration_s;
      o.repeat_seed = scene.seed;
      report = sim.run(o);
      source->finish(report.stop_reason);
      ended = true;
    });
  }
  ~LiveRun() {
    server->stop();  // the server is the channel's producer: stop it first
    channel.request_stop();
    servo.join();
  }
  std::uint16_t port() const { return server->port(); }
  json latest() const { return json::parse(http_get(port(), "/api/latest").body); }
  // Waits until the engine's time has passed `t` (the hand has settled by 1 s).
  void wait_for(double t) const {
    for (int i = 0; i < 500 && latest()["time_s"].get<double>() < t; ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
};

bool is_tick(const json& m) { return m["type"] == "tick"; }

}  // namespace

TEST_CASE("a page gets the scene, then the latest tick, never above the display rate", "[view]") {
  LiveRun run;
  WsClient page(run.port());
  const json scene = page.read();
  REQUIRE(scene["type"] == "scene");
  CHECK(scene["mode"] == "live");
  CHECK(scene["name"] == "flat_wall");
  CHECK(scene["controls"] == true);
  CHECK(scene["stabilizer"] == "none");
  const auto& found = scene["stabilizers"];
  for (const char* s : {"none", "sfa", "extended_sfa", "tdpa", "virtual_coupling"})
    CHECK(std::find(found.begin(), found.end(), s) != found.end());
  REQUIRE(scene["objects"].size() == 1);
  const json& floor = scene["objects"][0];
  CHECK(floor["shape"] == "plane");
  CHECK(floor["normal"] == json({0.0, 1.0, 0.0}));
  CHECK(floor["orientation_xyzw"] == json({0.0, 0.0, 0.0, 1.0}));
  CHECK(floor["length_m"].is_null());  // infinite in the scene, null in JSON
  CHECK(floor["material"]["stiffness_N_per_m"].get<double>() == Approx(800.0));
  CHECK(scene["device"]["rate_hz"].get<double>() == Approx(1000.0));
  CHECK(scene["device"]["max_force_N"].get<double>() == Approx(8.5));

  // Ticks over 2 s of wall time, none older than the last (on a busy
  // machine the servo may not tick between two frames: the same one again).
  // The server sleeps a display period (1/60 s) between sends and never
  // bursts to catch up, so at most 121 can come on any machine; how many
  // fewer come depends on the machine's load, so only "some" is asserted.
  const auto start = std::chrono::steady_clock::now();
  std::size_t ticks = 0;
  std::uint64_t last_seq = 0;
  while (std::chrono::steady_clock::now() - start < std::chrono::seconds(2)) {
    json m = page.read();
    if (!is_tick(m)) continue;
    CHECK(m["seq"].get<std::uint64_t>() >= last_seq);
    last_seq = m["seq"].get<std::uint64_t>();
    ++ticks;
  }
  CHECK(ticks >= 1);
  CHECK(ticks <= 125);  // the 121 of 2 s at 60 Hz, and the reads' edges

  // The flat wall's hand pushes 1 N: at rest on the 800 N/m floor,
  // e = F/k = 1.25 mm and F.n/e = k.
  run.wait_for(1.0);
  const json t = run.latest();
  CHECK(t["force_N"][1].get<double>() == Approx(1.0).epsilon(0.05));
  CHECK(t["penetration_m"].get<double>() == Approx(1.25e-3).epsilon(0.05));
  CHECK(t["secant_stiffness_N_per_m"].get<double>() == Approx(800.0).epsilon(0.05));
  REQUIRE(t["contacts"].size() == 1);
  CHECK(t["contacts"][0]["object"] == 0);
  CHECK(t["contacts"][0]["normal"][1].get<double>() == Approx(1.0));
  CHECK(t["stabilizer"] == "none");
  CHECK(t["running"] == true);
}

TEST_CASE("commands are applied by the servo loop, and bad ones change nothing", "[view]") {
  LiveRun run;
  WsClient page(run.port());
  REQUIRE(page.read()["type"] == "scene");
  auto send = [&](const json& m) { page.send(m.dump()); };

  // A stiffer floor under the plain spring: the 1 N push now sinks 0.5 mm.
  run.wait_for(1.0);
  send({{"type", "stiffness"}, {"id", 1}, {"object", 0}, {"stiffness", "2 N/mm"}});
  json r = page.reply_to(1);
  REQUIRE(r["ok"] == true);
  CHECK(r["command"] == "stiffness");
  const json changed = page.read_until([](const json& m) { return m["type"] == "scene"; });
  CHECK(changed["objects"][0]["material"]["stiffness_N_per_m"].get<double>() == Approx(2000.0));
  const json result = page.result_of(1);
  REQUIRE(result.is_object());
  CHECK(result["stiffness_N_per_m"].get<double>() == Approx(2000.0));
  CHECK(result["message"].get<std::string>().find("floor: stiffness 0.8 -> 2 N/mm") != std::string::npos);
  // The hand rings on the stiffer spring, then settles at e = F/k = 0.5 mm.
  // Settled = within 5 % for 200 ms in a row.
  int settled_for = 0;
  for (int i = 0; i < 1000 && settled_for < 20; ++i) {
    const json t = run.latest();
    const bool near = std::abs(t["penetration_m"].get<double>() - 0.5e-3) < 0.025e-3 &&
                      std::abs(t["force_N"][1].get<double>() - 1.0) < 0.05;
    settled_for = near ? settled_for + 1 : 0;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  CHECK(settled_for == 20);

  // Swap to SFA: the reply at once, the result once its blend is over, and
  // every tick after it names SFA.
  send({{"type", "swap"}, {"id", "s"}, {"stabilizer", "sfa"}});
  r = page.reply_to("s");
  REQUIRE(r["ok"] == true);
  CHECK(r["message"] == "swap to sfa queued (cross-fade over 50 ms)");
  const json swapped = page.result_of("s");
  REQUIRE(swapped.is_object());
  CHECK(swapped["stabilizer"] == "sfa");
  CHECK(swapped["force_before_N"].get<double>() == Approx(1.0).epsilon(0.1));
  const json after = page.read_until(is_tick);
  CHECK(after["stabilizer"] == "sfa");
  CHECK(after["swaps"] == 1);
  CHECK(after["blend"] == 1.0);
  CHECK_FALSE(after["signals"].empty());
  const std::uint64_t seq_before = after["seq"];

  // Refused, each with a message naming what is wrong; nothing changes.
  struct Bad {
    std::string frame;
    std::string message;
  };
  const Bad bad[] = {
      {R"({"type": "swap", "id": 2, "stabilizer": "sfa2"})", "unknown stabilizer \"sfa2\"; the registry found: "},
      {R"({"type": "swap", "id": 3})", "swap needs \"stabilizer\""},
      {R"({"type": "stiffness", "id": 4, "object": 0, "stiffness": "-5 N/mm"})", "\"stiffness\" -5 N/mm is out of range: from 0 to 1000 N/mm"},
      {R"({"type": "stiffness", "id": 5, "object": 0, "stiffness": "5 kg"})", "\"stiffness\""},
      {R"({"type": "stiffness", "id": 6, "object": 3, "stiffness": 100})", "\"object\" 3 is not an object of this scene (it has 1)"},
      {R"({"type": "stiffness", "id": 7, "object": 0})", "stiffness needs \"stiffness\""},
      {R"({"type": "stiffness", "id": 8, "object": 0, "stiffness": "2e9 N/mm"})", "out of range"},
      {R"({"type": "fly", "id": 9})", "unknown command \"fly\"; a live run takes swap, stiffness and stop"},
      {R"({"type": "seek", "id": 10, "time_s": 1})", "\"seek\" is for recorded logs"},
      {R"({"id": 11})", "a command is a JSON object with a string \"type\""},
      {R"([1, 2])", "a command is a JSON object"},
      {"{nope", "not JSON: {nope"},
  };
  for (const Bad& b : bad) {
    INFO(b.frame);
    page.send(b.frame);
    const json answer = page.read_until([](const json& m) { return m["type"] == "reply"; });
    CHECK(answer["ok"] == false);
    CHECK(answer["message"].get<std::string>().find(b.message) != std::string::npos);
  }
  page.send_binary("\x01\x02");
  const json binary = page.read_until([](const json& m) { return m["type"] == "reply"; });
  CHECK(binary["message"].get<std::string>().find("binary frames are not taken") != std::string::npos);

  std::this_thread::sleep_for(std::chrono::milliseconds(50));  // 50 more servo ticks
  const json now = run.latest();
  CHECK(now["stabilizer"] == "sfa");
  CHECK(now["swaps"] == 1);
  CHECK(now["seq"].get<std::uint64_t>() > seq_before);  // the servo loop kept running
  CHECK(json::parse(http_get(run.port(), "/api/scene").body)["objects"][0]["material"]["stiffness_N_per_m"] == 2000.0);

  // Stop: zero force, the run ends, and the page is told why. A stiffness
  // sent just before it never settles: its result says so.
  send({{"type", "stiffness"}, {"id", 14}, {"object", 0}, {"stiffness", "1 N/mm"}});
  send({{"type", "stop"}, {"id", 12}});
  CHECK(page.reply_to(14)["ok"] == true);
  CHECK(page.reply_to(12)["ok"] == true);
  for (int i = 0; i < 200 && !run.ended; ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  REQUIRE(run.ended);
  CHECK(run.report.stop_reason == "emergency stop: stop requested (signal or application)");
  // The frame that sees the end sends the unfinished result, then the tick.
  const json unfinished = page.result_of(14);
  REQUIRE(unfinished.is_object());
  CHECK(unfinished["ok"] == false);
  CHECK(unfinished["message"].get<std::string>().find("the run ended before the stiffness took effect") != std::string::npos);
  const json last = page.read_until([](const json& m) { return m["type"] == "tick" && m["running"] == false; });
  CHECK(last["fault"] == "emergency stop: stop requested (signal or application)");
  send({{"type", "swap"}, {"id", 13}, {"stabilizer", "none"}});
  CHECK(page.reply_to(13)["message"].get<std::string>().find("the run has ended") != std::string::npos);
}

TEST_CASE("HTTP serves the page, the scene and the latest tick, and nothing else", "[view]") {
  LiveRun run;
  auto index = http_get(run.port(), "/");
  CHECK(index.status == 200);
  CHECK(index.content_type == "text/html; charset=utf-8");
  CHECK(index.body.find("test page") != std::string::npos);
  auto script = http_get(run.port(), "/static/page.js");
  CHECK(script.status == 200);
  CHECK(script.content_type == "text/javascript; charset=utf-8");

  auto latest = http_get(run.port(), "/api/latest");
  CHECK(latest.status == 200);
  CHECK(latest.content_type == "application/json");
  const json tick = json::parse(latest.body);
  for (const char* key : {"time_s", "position_m", "proxy_m", "force_N", "contacts", "stabilizer", "seq"})
    CHECK(tick.contains(key));
  CHECK(json::parse(http_get(run.port(), "/api/scene").body)["type"] == "scene");

  // Not HTTP at all: a 400, and the server goes on.
  CHECK(haptic::test::raw_exchange(run.port(), "\x16\x03\x01\x02\x00 not http\r\n\r\n", 63).rfind("HTTP/1.1 400", 0) == 0);
  CHECK(http_get(run.port(), "/api/latest").status == 200);

  // Only the view's own page may open the WebSocket, and only by an address.
  auto first_line = [&](const std::string& request) {
    const std::string text = haptic::test::raw_exchange(run.port(), request, 255);
    return text.substr(0, text.find('\r'));
  };
  const std::string port = std::to_string(run.port());
  const std::string host = "127.0.0.1:" + port;
  auto upgrade = [&](const std::string& host_header, const std::string& origin) {
    return "GET /ws HTTP/1.1\r\nHost: " + host_header + "\r\n" + (origin.empty() ? "" : "Origin: " + origin + "\r\n") +
           "Upgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
           "Sec-WebSocket-Version: 13\r\n\r\n";
  };
  CHECK(first_line(upgrade(host, "http://" + host)) == "HTTP/1.1 101 Switching Protocols");
  CHECK(first_line(upgrade(host, "")) == "HTTP/1.1 101 Switching Protocols");  // not a browser
  CHECK(first_line(upgrade(host, "http://evil.example")) == "HTTP/1.1 403 Forbidden");
  // DNS rebinding: another site's name resolving to this address.
  CHECK(first_line(upgrade("evil.example:" + port, "http://evil.example:" + port)) == "HTTP/1.1 403 Forbidden");
  CHECK(first_line("GET /api/latest HTTP/1.1\r\nHost: evil.example\r\n\r\n") == "HTTP/1.1 403 Forbidden");
  CHECK(first_line("GET /api/latest HTTP/1.1\r\nHost: localhost:" + port + "\r\n\r\n") == "HTTP/1.1 200 OK");

  // A port already taken is refused with the address.
  haptic::view::ViewOptions options;
  options.assets = test_assets();
  CHECK_THROWS_WITH(haptic::view::ViewServer(*run.source, {"127.0.0.1", run.port()}, options),
                    Catch::StartsWith("view: cannot listen on " + host + ": "));

  for (const char* target : {"/nope", "/static/../CMakeLists.txt", "/static/.hidden", "/static/",
                             "/api/mesh/0", "/api/mesh/x", "/api/mesh/99999999999"}) {
    INFO(target);
    const auto a = http_get(run.port(), target);
    CHECK(a.status == 404);
    CHECK(json::parse(a.body).contains("error"));
  }
}

TEST_CASE("a page that stops reading is dropped; the other pages and the servo loop go on", "[view][slow]") {
  haptic::view::ViewOptions options;
  options.display_rate_hz = 1000;  // fills the stuck page's socket buffers fast
  options.slow_client_timeout_s = 0.3;
  LiveRun run(options);
  WsClient stuck(run.port(), 4096);  // never read below
  WsClient reader(run.port());
  std::uint64_t seq = 0;
  std::size_t ticks = 0;
  for (int i = 0; i < 400 && run.server->slow_pages_dropped() == 0; ++i) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(50);
    while (std::chrono::steady_clock::now() < until) {
      const json m = reader.read();
      if (!is_tick(m)) continue;
      REQUIRE(m["seq"].get<std::uint64_t>() >= seq);
      seq = m["seq"];
      ++ticks;
    }
  }
  CHECK(run.server->slow_pages_dropped() == 1);
  CHECK(ticks > 50);
  CHECK_FALSE(run.ended);
  CHECK(run.latest()["running"] == true);
}
