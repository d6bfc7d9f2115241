// tiki-viewer in a real browser (headless Chromium), inside the test's private network namespace:
// world/state written on the team's domain, the page loads, draws the robots where the world state
// puts them, follows them when they move, shows the world model's delays, and draws at least 30
// times a second; on a log, the page shows the robots where the log had them at the time the
// slider picks, stays there while paused and runs on when played. What the page drew comes from the page itself (its report to /seen, the
// robots it put on the canvas).
#include <gtest/gtest.h>
#include <httplib.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <iostream>
#include <optional>
#include <string>
#include <thread>

#include <nlohmann/json.hpp>

#include "files.hpp"
#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/seq.hpp"
#include "tiki/record/log_file.hpp"
#include "ssl_gc_referee_message.pb.h"
#include "ssl_vision_wrapper.pb.h"

using namespace tiki;

namespace {

constexpr int kDomain = 7;
constexpr int kPort = 18080;

// Headless Chromium on a page of the viewer at port (as the README's screenshot takes it).
test::Proc browser_on(int port, const std::string& profile) {
  return test::Proc({TIKI_CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                     "--disable-background-networking", "--disable-component-update", "--disable-sync",
                     "--user-data-dir=" + profile, "--window-size=1400,800",
                     "http://127.0.0.1:" + std::to_string(port) + "/"}, true);
}

// The page at port, once the viewer serves it ("" if it never does).
std::string page_of(httplib::Client& http) {
  for (int i = 0; i < 100; ++i) {
    auto r = http.Get("/");
    if (r && r->status == 200) return r->body;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the viewer starting
  }
  return "";
}

dds::Sample<tiki_msg_WorldState> world(std::uint64_t frame, double x3, double y3) {
  dds::Sample<tiki_msg_WorldState> w(&tiki_msg_WorldState_desc);
  w->frame_id = frame;
  w->t_capture = now_s();
  w->t_state = w->t_capture;
  w->our_color = tiki_msg_TEAM_BLUE;
  w->latency = {0.042, 0.052, 0.025, 7};
  w->ball.pos = {0.5, -0.5};
  w->ball.vel = {1.0, 0.0};
  w->ball.visible = true;
  w->ball.confidence = 1;
  const auto robot = [&](bool ours, int id, double x, double y, double heading) {
    tiki_msg_RobotState r{};
    r.id = static_cast<std::uint8_t>(id);
    r.pos = {x, y};
    r.orientation = heading;
    r.visible = true;
    push(ours ? w->ours : w->theirs, r);
  };
  robot(true, 3, x3, y3, 0.5);
  robot(false, 5, -2.0, -1.0, 3.0);
  return w;
}

// A number of a report (NaN when missing or not a number: a page's report is input like any other).
double number(const nlohmann::json& j, const char* key) {
  return j.is_object() && j.contains(key) && j[key].is_number() ? j[key].get<double>() : std::nan("");
}

// The newest report of a page that drew our robot 3 near (x, y) (within tolerance), else nothing.
std::optional<nlohmann::json> drawn_at(const nlohmann::json& pages, double x, double y, double tolerance = 1e-3) {
  if (!pages.is_array()) return std::nullopt;
  for (const auto& p : pages) {
    if (!p.is_object() || !p.contains("robots") || !p["robots"].is_array()) continue;
    for (const auto& r : p["robots"]) {
      if (r.value("team", "") == "ours" && number(r, "id") == 3 && std::hypot(number(r, "x") - x, number(r, "y") - y) < tolerance) {
        return p;
      }
    }
  }
  return std::nullopt;
}

}  // namespace

TEST(ViewerBrowser, ThePageDrawsTheRobotsWhereTheWorldStatePutsThemAndFollowsThem) {
  test::Proc viewer({TIKI_VIEWER_BIN, "--domain=" + std::to_string(kDomain), "--port=" + std::to_string(kPort)}, true);
  dds::Participant p(kDomain);
  dds::Writer<tiki_msg_WorldState> out(p, topics::world_state);
  httplib::Client http("127.0.0.1", kPort);
  http.set_connection_timeout(1);

  // The page is served.
  const std::string page = page_of(http);
  ASSERT_FALSE(page.empty()) << viewer.output();
  EXPECT_NE(page.find("<canvas"), std::string::npos);

  test::TempDir profile;
  test::Proc browser = browser_on(kPort, profile.path);

  std::uint64_t frame = 0;
  double x = 1.0, y = 2.0;
  std::optional<nlohmann::json> report;
  // World states at 60 Hz for up to timeout_s; every tenth of a second, whether done().
  auto stream = [&](const std::function<bool()>& done, double timeout_s) {
    auto next = std::chrono::steady_clock::now();
    const auto end = next + std::chrono::duration<double>(timeout_s);
    for (int i = 1; next < end; ++i) {
      out.write(*world(++frame, x, y));
      if (i % 6 == 0 && done()) return true;
      next += std::chrono::microseconds(16667);
      std::this_thread::sleep_until(next);  // the stream's pace, not a wait for an event
    }
    return false;
  };
  auto follow = [&](double timeout_s) {
    report.reset();
    return stream([&] {
      auto r = http.Get("/seen");
      if (r && r->status == 200) report = drawn_at(nlohmann::json::parse(r->body, nullptr, false), x, y);
      return report.has_value();
    }, timeout_s);
  };
  auto seen = [&] {
    auto r = http.Get("/seen");
    auto st = http.Get("/state");
    return (r ? r->body : std::string("no answer")) + "\n" + (st ? st->body.substr(0, 600) : std::string());
  };
  ASSERT_TRUE(follow(60)) << "the page never drew robot 3 at (1, 2): " << seen() << "\n" << viewer.output();
  bool theirs = false;
  for (const auto& r : (*report)["robots"]) {
    theirs = theirs || (r.value("team", "") == "theirs" && number(r, "id") == 5 && std::abs(number(r, "x") + 2.0) < 1e-3);
  }
  EXPECT_TRUE(theirs) << report->dump();
  // The world model's delays, as the panel shows them.
  EXPECT_EQ(report->value("latency", ""), "vision 42 ms (25 ms more than stamped), loop 52 ms, from 7 starts of ours");

  // The world changes: the page follows.
  x = -3.0;
  y = 1.5;
  ASSERT_TRUE(follow(10)) << "the page never drew robot 3 at its new place: " << seen();
  // A second of drawing at the page's rate.
  stream([] { return false; }, 1.2);
  auto r = http.Get("/seen");
  ASSERT_TRUE(r && r->status == 200);
  const auto pages = nlohmann::json::parse(r->body, nullptr, false);
  ASSERT_TRUE(pages.is_array() && pages.size() == 1u) << r->body;
  std::cout << "the page drew " << number(pages[0], "fps") << " world states a second\n";
  EXPECT_GE(number(pages[0], "fps"), 30.0) << pages.dump();
  EXPECT_GT(number(pages[0], "frame_id"), 0);
}

namespace {

// A league log of 5 s: blue's robot 3 driving along the x axis at 1 m/s from 0 to 5 m, one camera
// at 60 Hz, the referee at 10 Hz (FORCE_START, blue on the -x half: the league's frame is blue's).
void write_log(const std::string& path, double t0) {
  record::LogWriter log(path);
  auto put = [&](double t, record::MessageType type, const std::string& bytes) {
    log.write(static_cast<std::int64_t>(t * 1e9), type, {reinterpret_cast<const std::uint8_t*>(bytes.data()), bytes.size()});
  };
  for (int i = 0; i <= 300; ++i) {
    const double t = t0 + i / 60.0, x = i / 60.0;
    ssl::SSL_WrapperPacket p;
    auto* d = p.mutable_detection();
    d->set_frame_number(static_cast<std::uint32_t>(i));
    d->set_t_capture(t);
    d->set_t_sent(t);
    d->set_camera_id(0);
    auto* r = d->add_robots_blue();
    r->set_confidence(1);
    r->set_robot_id(3);
    r->set_x(static_cast<float>(x * 1e3));
    r->set_y(0);
    r->set_orientation(0);
    r->set_pixel_x(0);
    r->set_pixel_y(0);
    put(t, record::MessageType::Vision2014, p.SerializeAsString());
    if (i % 6 != 0) continue;
    ssl::Referee ref;
    ref.set_packet_timestamp(static_cast<std::uint64_t>(t * 1e6));
    ref.set_stage(ssl::Referee::NORMAL_FIRST_HALF);
    ref.set_command(ssl::Referee::FORCE_START);
    ref.set_command_counter(1);
    ref.set_command_timestamp(static_cast<std::uint64_t>(t0 * 1e6));
    ref.set_blue_team_on_positive_half(false);
    for (auto* team : {ref.mutable_blue(), ref.mutable_yellow()}) {
      team->set_name("team");
      team->set_score(0);
      team->set_red_cards(0);
      team->set_yellow_cards(0);
      team->set_timeouts(4);
      team->set_timeout_time(300000000);
      team->set_goalkeeper(0);
    }
    put(t, record::MessageType::Refbox2013, ref.SerializeAsString());
  }
}

}  // namespace

TEST(ViewerBrowser, ALogIsShownWithPauseAndATimeSlider) {
  test::TempDir dir;
  const double t0 = 1.8e9;
  write_log(dir.path + "/match.log", t0);
  constexpr int kReplayPort = 18081;
  test::Proc viewer({TIKI_VIEWER_BIN, "--log=" + dir.path + "/match.log", "--port=" + std::to_string(kReplayPort)}, true);
  httplib::Client http("127.0.0.1", kReplayPort);
  http.set_connection_timeout(1);
  ASSERT_FALSE(page_of(http).empty()) << viewer.output();
  test::TempDir profile;
  test::Proc browser = browser_on(kReplayPort, profile.path);

  // Until the page reports robot 3 near x at the log time t (s into the log): the report, or nothing.
  auto drawn = [&](double x, double t, double timeout_s) -> std::optional<nlohmann::json> {
    const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(timeout_s);
    while (std::chrono::steady_clock::now() < end) {
      auto r = http.Get("/seen");
      if (r && r->status == 200) {
        auto p = drawn_at(nlohmann::json::parse(r->body, nullptr, false), x, 0.0, 0.05);
        if (p && std::abs(number(*p, "replay_t") - t0 - t) < 0.02) return p;
      }
      std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the page reports twice a second
    }
    return std::nullopt;
  };
  auto control = [&](const std::string& body) {
    auto r = http.Post("/replay", body, "application/json");
    return r && r->status == 200;
  };

  // Paused and put at 1 s, then at 3 s: the page draws the robot where the log had it then.
  ASSERT_TRUE(control(R"({"pause": true, "t": )" + std::to_string(t0 + 1.0) + "}"));
  ASSERT_TRUE(drawn(1.0, 1.0, 30).has_value()) << "robot 3 never drawn at 1 m, 1 s into the log\n" << viewer.output();
  ASSERT_TRUE(control(R"({"t": )" + std::to_string(t0 + 3.0) + "}"));
  const auto at3 = drawn(3.0, 3.0, 10);
  ASSERT_TRUE(at3.has_value()) << "robot 3 never drawn at 3 m after the slider moved";
  // Paused, the page stays there (the report after the next still shows 3 s).
  const auto again = drawn(3.0, 3.0, 10);
  ASSERT_TRUE(again.has_value());
  // Played on, the time runs.
  ASSERT_TRUE(control(R"({"pause": false})"));
  std::optional<nlohmann::json> later;
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  while (!later && std::chrono::steady_clock::now() < end) {
    auto r = http.Get("/seen");
    auto pages = r ? nlohmann::json::parse(r->body, nullptr, false) : nlohmann::json();
    if (pages.is_array() && !pages.empty() && number(pages[0], "replay_t") > t0 + 3.3) {
      later = pages[0];
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_TRUE(later.has_value()) << "the log's time did not run on after play";
}
