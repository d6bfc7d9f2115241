// tiki-worldmodel: vision/frame (+ game/referee, radio/feedback) -> world/state once per vision cycle.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/team.hpp"
#include "tiki/worldmodel/world_builder.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("worldmodel", "camera frames to one world state in our frame (we attack +x)");
  auto& color = cfg.add("our_color", "blue", "-", "our team's colour: blue or yellow");
  auto& defend_pos = cfg.add("defend_positive_x", false, "-",
                             "our half until the referee says which one we defend");
  auto& camera_timeout = cfg.add("camera_timeout_s", 0.1, "s",
                                 "a camera frame older than this (vs the newest) is left out");
  auto& keep_lost = cfg.add("keep_lost_s", 0.5, "s", "how long an object not seen is kept");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::worldmodel::Settings s;
    s.our_color = tiki::team_color(color());
    s.default_defend_positive_x = defend_pos();
    s.camera_timeout_s = camera_timeout();
    s.keep_lost_s = keep_lost();
    tiki::worldmodel::WorldBuilder world(s);

    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_VisionFrame> frames(p, tiki::topics::vision_frame);
    tiki::dds::Reader<tiki_msg_RefereeState> referee(p, tiki::topics::game_referee);
    tiki::dds::Reader<tiki_msg_RobotFeedback> feedback(p, tiki::topics::radio_feedback);
    tiki::dds::Writer<tiki_msg_WorldState> out(p, tiki::topics::world_state);

    bool flipped = world.flipped();
    spdlog::info("we are {}; attacking +x {}", color(), flipped ? "(league frame mirrored)" : "");
    svc.loop().on_data(referee, [&](auto& samples) {
      for (auto& r : samples) {
        if (r.valid()) world.set_referee(*r);
      }
      if (world.flipped() != flipped) {
        flipped = world.flipped();
        spdlog::info("sides changed: league frame {}mirrored", flipped ? "" : "not ");
      }
    });
    svc.loop().on_data(feedback, [&](auto& samples) {
      for (auto& f : samples) {
        if (f.valid()) world.set_feedback(*f);
      }
    });
    svc.loop().on_data(frames, [&](auto& samples) {
      for (auto& f : samples) {
        if (!f.valid()) continue;
        if (world.add_frame(*f)) {
          auto w = world.build();
          out.write(*w);
          svc.cycle_done(tiki::now_s() - w->t_capture);
        }
      }
    });
    svc.run();
  });
}
