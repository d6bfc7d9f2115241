// tiki-viewer: a web page (default http://127.0.0.1:8080, loopback only) with the live field of one
// team's DDS domain: geometry, robots with their roles and intents, the ball, the referee, every
// process's status, the searches' pass points, best passes, running grid and shot rays, and what
// the decider chose and why. GET / is the page, GET /state the newest sample of every topic shown,
// POST /seen a page's report of what it drew (GET /seen lists the pages heard from).
// With --log a recorded match instead (the league's log, and tiki's topics file beside it): the
// same page with a pause button and a time slider (POST /replay {"pause", "t", "speed"}).
#include <httplib.h>
#include <spdlog/spdlog.h>

#include <memory>
#include <mutex>
#include <set>
#include <thread>

#include "tiki/common/clock.hpp"
#include "tiki/common/json_topics.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/team.hpp"
#include "tiki/viewer/log_view.hpp"
#include "tiki/viewer/page.hpp"
#include "tiki/viewer/view_state.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("viewer", "a web page with the live field, the searches and the decisions of one team");
  auto& address = cfg.add("address", "127.0.0.1", "-", "the address the page is served on (loopback unless a venue says otherwise)");
  auto& port = cfg.add("port", 8080, "-", "the page's TCP port");
  auto& log = cfg.add("log", "", "path", "a recorded match (the league's log) shown instead of the live topics");
  auto& topics_log = cfg.add("topics_log", "", "path", "tiki's topics file beside that log (decisions, maps)");
  auto& color = cfg.add("our_color", "blue", "-", "whose view of the log: blue or yellow");
  auto& physics = tiki::add_physics_param(cfg, "the ball and robots for rebuilding a log's world");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::viewer::ViewState view;
    std::unique_ptr<tiki::viewer::LogView> replay;
    if (!log().empty()) {
      replay = std::make_unique<tiki::viewer::LogView>(log(), topics_log(), tiki::team_color(color()),
                                                       tiki::load_physics(physics()));
      spdlog::info("{}: {} samples over {:.1f} s", log(), replay->samples(), replay->end() - replay->begin());
    }
    std::mutex clock_mutex;
    tiki::viewer::Playback clock(replay ? replay->begin() : 0, replay ? replay->end() : 0, tiki::now_s());
    const std::set<std::string> shown = {"vision/geometry", "world/state",  "game/referee", "decision/debug",
                                         "decision/intent", "skills/state", "pass/map",     "shot/map",
                                         "run/map",         "system/status"};
    std::unique_ptr<tiki::JsonTopics> taps;  // live only
    if (!replay) {
      taps = std::make_unique<tiki::JsonTopics>(svc.loop(), svc.participant(), shown,
          [&](const std::string& topic, const nlohmann::json& s) {
            view.on(topic, s, tiki::now_s());
            if (topic == "world/state") svc.cycle_done();
          },
          [&](const std::string& topic) { return view.wanted(topic, tiki::now_s()); });
    }

    httplib::Server http;
    http.set_tcp_nodelay(true);  // small answers at 60 a second: no waiting for the delayed ACK
    http.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(tiki::viewer::page_html(), "text/html; charset=utf-8");
    });
    http.Get("/state", [&](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      if (!replay) {
        res.set_content(view.snapshot_text(tiki::now_s()), "application/json");
        return;
      }
      std::lock_guard<std::mutex> lock(clock_mutex);
      const double now = tiki::now_s(), t = clock.at(now);
      nlohmann::json j = replay->snapshot(t);
      j["t"] = t;
      j["replay"] = clock.state(now);
      res.set_content(j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace), "application/json");
    });
    http.Post("/replay", [&](const httplib::Request& req, httplib::Response& res) {
      std::lock_guard<std::mutex> lock(clock_mutex);
      if (!replay || !clock.control(nlohmann::json::parse(req.body, nullptr, false), tiki::now_s())) res.status = 400;
    });
    http.Post("/seen", [&](const httplib::Request& req, httplib::Response& res) {
      const auto j = nlohmann::json::parse(req.body, nullptr, false);
      if (!view.report(j, tiki::now_s())) {
        res.status = 400;
        spdlog::warn("a page's report refused: no JSON object with a page id ({} bytes)", req.body.size());
      }
    });
    http.Get("/seen", [&](const httplib::Request&, httplib::Response& res) {
      res.set_content(view.pages(tiki::now_s()).dump(), "application/json");
    });
    if (!http.bind_to_port(address(), port())) {
      throw std::runtime_error("cannot serve on " + address() + ":" + std::to_string(port()));
    }
    spdlog::info("serving http://{}:{}/", address(), port());
    svc.set_note("http://" + address() + ":" + std::to_string(port()) + "/");
    std::thread server([&] { http.listen_after_bind(); });
    svc.run();
    http.stop();
    server.join();
  });
}
