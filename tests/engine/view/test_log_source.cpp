// The view of a recorded log (haptic view LOG.csv): rows played back at a
// speed, pause and seek, against the recorder's own numbers; bad logs and
// commands a log cannot take.
#include <catch2/catch.hpp>

#include <fstream>

#include "haptic/scene_builder.hpp"
#include "haptic/errors.hpp"
#include "haptic/recorder.hpp"
#include "haptic/rig.hpp"
#include "haptic/simulator.hpp"
#include "haptic/view/log_source.hpp"
#include "haptic/view/view_server.hpp"
#include "test_paths.hpp"
#include "view_client.hpp"

namespace {

using haptic::view::LogSource;
using nlohmann::json;

std::filesystem::path temp_file(const std::string& name) { return std::filesystem::temp_directory_path() / name; }

// A fast run of a scene, recorded to a CSV as `haptic run --record` writes it.
std::unique_ptr<haptic::Recorder> record(const haptic::Scene& scene, const std::filesystem::path& csv) {
  auto rig = haptic::build_rig(scene, haptic::test::registry());
  haptic::Simulator sim(*rig);
  sim.record(4000);
  haptic::RunOptions o;
  o.duration_s = scene.duration_s;
  REQUIRE(sim.run(o).stop_reason.empty());
  auto recorder = sim.take_recorder();
  recorder->write_csv(csv);
  return recorder;
}

std::vector<json> none;

json command(LogSource& source, json m) { return source.command(m, none); }

void write(const std::filesystem::path& file, const std::string& text) { std::ofstream(file) << text; }

}  // namespace

TEST_CASE("a log plays back at its speed, pauses and seeks, row for row", "[view][log]") {
  const haptic::Scene scene = haptic::load_scene(haptic::test::scene_path("flat_wall.json"));
  const auto csv = temp_file("haptic_view_flat_wall.csv");
  const auto recorder = record(scene, csv);
  LogSource source(csv, &scene);
  REQUIRE(source.rows() == recorder->rows());

  const json s = source.scene();
  CHECK(s["mode"] == "log");
  CHECK(s["controls"] == false);
  CHECK(s["objects"].size() == 1);
  CHECK(s["playback"]["rows"] == recorder->rows());
  CHECK(s["playback"]["duration_s"].get<double>() == Approx(source.end_s() - source.start_s()));

  // Seek to a recorded instant: the tick is that row, exactly.
  REQUIRE(command(source, {{"type", "pause"}})["ok"] == true);
  const std::size_t row = 1500;
  const double t = recorder->at(row, recorder->column("time_s"));
  REQUIRE(command(source, {{"type", "seek"}, {"time_s", t}})["ok"] == true);
  json tick = source.tick();
  CHECK(tick["seq"] == row);
  CHECK(tick["time_s"].get<double>() == t);
  CHECK(tick["position_m"][1].get<double>() == recorder->at(row, recorder->column("y_m")));
  CHECK(tick["force_N"][1].get<double>() == recorder->at(row, recorder->column("fy_N")));
  CHECK(tick["proxy_m"][1].get<double>() == recorder->at(row, recorder->column("proxy_y_m")));
  CHECK(tick["penetration_m"].get<double>() == recorder->at(row, recorder->column("penetration_m")));
  // In contact, the contact is the proxy with its normal along proxy - position (+y here).
  REQUIRE(tick["contacts"].size() == 1);
  CHECK(tick["contacts"][0]["normal"][1].get<double>() == Approx(1.0));
  CHECK(tick["contacts"][0]["object"].is_null());
  CHECK(tick["playback"]["playing"] == false);
  CHECK(tick["signals"].contains("force_N"));  // the "stabilizer.force_N" column of `none`

  // Paused, time stands; playing at 2x, 0.1 s of wall time is 0.2 s of log.
  source.poll(0.1, none);
  CHECK(source.time_s() == t);
  REQUIRE(command(source, {{"type", "speed"}, {"speed", 2}})["ok"] == true);
  REQUIRE(command(source, {{"type", "seek"}, {"time_s", 0.5}})["ok"] == true);
  REQUIRE(command(source, {{"type", "play"}})["ok"] == true);
  source.poll(0.1, none);
  CHECK(source.time_s() == Approx(0.7));
  tick = source.tick();
  CHECK(tick["time_s"].get<double>() <= 0.7);
  CHECK(tick["time_s"].get<double>() > 0.7 - 1.5e-3);  // the last row at or before 0.7 s

  // Past the end it stops at the last row; play starts it over.
  source.poll(10.0, none);
  CHECK_FALSE(source.playing());
  CHECK(source.tick()["seq"] == recorder->rows() - 1);
  REQUIRE(command(source, {{"type", "play"}})["ok"] == true);
  CHECK(source.time_s() == source.start_s());

  // What a log cannot take.
  CHECK(command(source, {{"type", "speed"}, {"speed", 0}})["message"] == "speed needs \"speed\" from 0.01 to 100 (1 = real time)");
  CHECK(command(source, {{"type", "speed"}, {"speed", "fast"}})["ok"] == false);
  CHECK(command(source, {{"type", "seek"}, {"time_s", 99}})["message"].get<std::string>().rfind("seek needs \"time_s\" within the log", 0) == 0);
  CHECK(command(source, {{"type", "swap"}, {"stabilizer", "sfa"}})["message"] ==
        "a recorded log cannot be changed: \"swap\" needs a live run (haptic run --view)");
  CHECK(command(source, {{"type", "stop"}})["ok"] == false);
  CHECK(command(source, {{"type", "rewind"}})["message"] ==
        "unknown command \"rewind\"; a log takes play, pause, seek and speed");
}

TEST_CASE("a log of several devices is shown one device at a time", "[view][log]") {
  const haptic::Scene scene = haptic::load_scene(haptic::test::scene_path("two_hands.json"));
  const auto csv = temp_file("haptic_view_two_hands.csv");
  const auto recorder = record(scene, csv);
  CHECK_THROWS_WITH(LogSource(csv, &scene), Catch::Contains("the log has several devices (left, right); --device NAME picks one"));
  CHECK_THROWS_WITH(LogSource(csv, &scene, "middle"), Catch::Contains("no device \"middle\" in the log (it has left, right)"));
  LogSource right(csv, &scene, "right");
  const json tick = right.tick();
  CHECK(tick["position_m"][0].get<double>() == recorder->at(0, recorder->column("right.x_m")));
  CHECK(right.scene()["device"]["name"] == "right");
}

TEST_CASE("a bad log is refused with its file, line and column", "[view][log]") {
  const auto csv = temp_file("haptic_view_bad.csv");
  const std::string where = csv.string();
  auto refused = [&](const std::string& text, const std::string& message) {
    write(csv, text);
    INFO(text);
    CHECK_THROWS_WITH(LogSource(csv, nullptr), message);
  };
  const std::string header = "time_s,x_m,y_m,z_m,fx_N,fy_N,fz_N\n";
  refused("", where + ": the log is empty (expected a header line of column names)");
  refused(header, where + ": the log has a header but no rows");
  refused("time_s,x_m,y_m,z_m\n0,0,0,0\n", where + ": line 1: no column \"fx_N\" (a log of haptic run --record has it)");
  refused(header + "0,0,0,0,0,0,0\n0.001,0,oops,0,0,0,0\n", where + ": line 3, column 3 (y_m): \"oops\" is not a number");
  refused(header + "0,0,0,0,0,0\n", where + ": line 2: 6 values for 7 columns");
  refused(header + "0.002,0,0,0,0,0,0\n0.001,0,0,0,0,0,0\n", where + ": line 3: time_s 0.001 is not finite or goes back in time");
  refused(header + "0,1e999,0,0,0,0,0\n", where + ": line 2, column 2 (x_m): \"1e999\" is not a number");
  CHECK_THROWS_WITH(LogSource(temp_file("haptic_view_no_such.csv"), nullptr),
                    Catch::Contains("haptic_view_no_such.csv: cannot read the log"));

  // Values the recorder writes are values: a denormal, inf, nan.
  write(csv, header + "0,4.9406564584124654e-324,inf,nan,0,0,0\n");
  LogSource odd(csv, nullptr);
  CHECK(odd.tick()["position_m"][0].get<double>() == 4.9406564584124654e-324);
  CHECK(json::parse(odd.tick().dump())["position_m"][1].is_null());  // JSON has no infinity: null on the wire

  // A log from elsewhere with only the required columns plays, without objects.
  write(csv, header + "0,0,0.001,0,0,0,0\n0.01,0,-0.001,0,0,0.8,0\n");
  LogSource minimal(csv, nullptr);
  command(minimal, {{"type", "seek"}, {"time_s", 0.01}});
  CHECK(minimal.tick()["force_N"][1] == 0.8);
  CHECK(minimal.scene()["objects"].empty());
}

TEST_CASE("the log's page is served over the WebSocket with its playback state", "[view][log]") {
  const haptic::Scene scene = haptic::load_scene(haptic::test::scene_path("mesh_torus.json"));
  const auto csv = temp_file("haptic_view_torus.csv");
  write(csv, "time_s,x_m,y_m,z_m,fx_N,fy_N,fz_N\n0,0,0.05,0,0,0,0\n1,0,0.04,0,0,0,0\n");
  LogSource source(csv, &scene);
  command(source, {{"type", "pause"}});
  haptic::view::ViewOptions options;
  options.assets = std::filesystem::temp_directory_path();
  haptic::view::ViewServer server(source, {"127.0.0.1", 0}, options);
  server.start();
  haptic::test::WsClient page(server.port());
  const json s = page.read();
  CHECK(s["mode"] == "log");
  REQUIRE(s["objects"][0]["shape"] == "mesh");
  CHECK(s["objects"][0]["mesh_url"] == "/api/mesh/0");
  // The mesh is served as it is on disk.
  const auto mesh = haptic::test::http_get(server.port(), "/api/mesh/0");
  CHECK(mesh.status == 200);
  std::ifstream file(scene.objects[0].mesh_file, std::ios::binary);
  CHECK(mesh.body == std::string(std::istreambuf_iterator<char>(file), {}));

  page.send(R"({"type": "seek", "id": 1, "time_s": 1})");
  CHECK(page.reply_to(1)["ok"] == true);
  const json tick = page.read_until([](const json& m) { return m["type"] == "tick" && m["seq"] == 1; });
  REQUIRE(tick.is_object());
  CHECK(tick["position_m"][1] == 0.04);
  CHECK(tick["playback"]["playing"] == false);
  page.send(R"({"type": "stiffness", "id": 2, "object": 0, "stiffness": 100})");
  CHECK(page.reply_to(2)["ok"] == false);
  server.stop();
}
