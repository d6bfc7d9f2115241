// tiki-viewer in a real browser (headless Chromium), inside the test's private network namespace:
// world/state written on the team's domain, the page loads, draws the robots where the world state
// puts them, follows them when they move, and draws at least 30 times a second. What the page drew
// comes from the page itself (its report to /seen, the robots it put on the canvas).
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

using namespace tiki;

namespace {

constexpr int kDomain = 7;
constexpr int kPort = 18080;

dds::Sample<tiki_msg_WorldState> world(std::uint64_t frame, double x3, double y3) {
  dds::Sample<tiki_msg_WorldState> w(&tiki_msg_WorldState_desc);
  w->frame_id = frame;
  w->t_capture = now_s();
  w->t_state = w->t_capture;
  w->our_color = tiki_msg_TEAM_BLUE;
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

// The newest report of a page that drew our robot 3 near (x, y) (within 1 mm), else nothing.
std::optional<nlohmann::json> drawn_at(const nlohmann::json& pages, double x, double y) {
  for (const auto& p : pages) {
    for (const auto& r : p["robots"]) {
      if (r["team"] == "ours" && r["id"] == 3 && std::hypot(r["x"].get<double>() - x, r["y"].get<double>() - y) < 1e-3) {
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
  std::string page;
  for (int i = 0; i < 100 && page.empty(); ++i) {
    auto r = http.Get("/");
    if (r && r->status == 200) page = r->body;
    else std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the viewer starting
  }
  ASSERT_FALSE(page.empty()) << viewer.output();
  EXPECT_NE(page.find("<canvas"), std::string::npos);

  test::TempDir profile;
  test::Proc browser({TIKI_CHROMIUM, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
                      "--disable-background-networking", "--disable-component-update", "--disable-sync",
                      "--user-data-dir=" + profile.path, "--window-size=1400,800",
                      "http://127.0.0.1:" + std::to_string(kPort) + "/"}, true);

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
    theirs = theirs || (r["team"] == "theirs" && r["id"] == 5 && std::abs(r["x"].get<double>() + 2.0) < 1e-3);
  }
  EXPECT_TRUE(theirs) << report->dump();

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
  std::cout << "the page drew " << pages[0]["fps"].get<double>() << " world states a second\n";
  EXPECT_GE(pages[0]["fps"].get<double>(), 30.0) << pages.dump();
  EXPECT_GT(pages[0]["frame_id"].get<double>(), 0);
}
