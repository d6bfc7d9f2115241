// tiki-viewer: a web page (default http://127.0.0.1:8080, loopback only) with the live field of one
// team's DDS domain: geometry, robots with their roles and intents, the ball, the referee, every
// process's status, the searches' pass points, best passes, running grid and shot rays, and what
// the decider chose and why. GET / is the page, GET /state the newest sample of every topic shown,
// POST /seen a page's report of what it drew (GET /seen lists the pages heard from).
#include <httplib.h>
#include <spdlog/spdlog.h>

#include <set>
#include <thread>

#include "tiki/common/clock.hpp"
#include "tiki/common/json_topics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/viewer/page.hpp"
#include "tiki/viewer/view_state.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("viewer", "a web page with the live field, the searches and the decisions of one team");
  auto& address = cfg.add("address", "127.0.0.1", "-", "the address the page is served on (loopback unless a venue says otherwise)");
  auto& port = cfg.add("port", 8080, "-", "the page's TCP port");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::viewer::ViewState view;
    const std::set<std::string> shown = {"vision/geometry", "world/state",  "game/referee", "decision/debug",
                                         "decision/intent", "skills/state", "pass/map",     "shot/map",
                                         "run/map",         "system/status"};
    tiki::JsonTopics taps(svc.loop(), svc.participant(), shown, [&](const std::string& topic, const nlohmann::json& s) {
      view.on(topic, s, tiki::now_s());
      if (topic == "world/state") svc.cycle_done();
    }, [&](const std::string& topic) { return view.wanted(topic, tiki::now_s()); });

    httplib::Server http;
    http.set_tcp_nodelay(true);  // small answers at 60 a second: no waiting for the delayed ACK
    http.Get("/", [](const httplib::Request&, httplib::Response& res) {
      res.set_content(tiki::viewer::page_html(), "text/html; charset=utf-8");
    });
    http.Get("/state", [&](const httplib::Request&, httplib::Response& res) {
      res.set_header("Cache-Control", "no-store");
      res.set_content(view.snapshot_text(tiki::now_s()), "application/json");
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
