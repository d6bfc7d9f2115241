// tiki-worldmodel: vision/frame (+ game/referee, radio/feedback) -> world/state once per vision cycle.
#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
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
  auto& max_prediction = cfg.add("max_prediction_s", 0.1, "s",
                                 "the state is predicted to now, at most this far past the newest frame");
  auto& vision_noise = cfg.add("vision_noise_m", 0.003, "m", "position noise of the vision");
  auto& robot_accel_noise = cfg.add("robot_accel_noise", 6.0, "m/s^2",
                                    "how hard a robot may change its speed unannounced");
  auto& physics = cfg.add("physics", tiki::default_physics_path(), "path",
                          "the shared physics parameters (ball, robot classes)");
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    tiki::worldmodel::Settings s;
    s.our_color = tiki::team_color(color());
    s.default_defend_positive_x = defend_pos();
    s.camera_timeout_s = camera_timeout();
    s.keep_lost_s = keep_lost();
    s.max_prediction_s = max_prediction();
    s.filter.robot_sigma_pos = vision_noise();
    s.filter.ball_sigma_pos = vision_noise();
    s.filter.robot_accel_noise = robot_accel_noise();
    const tiki::Physics phys = tiki::load_physics(physics());
    s.ball = phys.ball;
    s.robot_radius = phys.ours.radius;
    tiki::worldmodel::WorldBuilder world(s);

    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_VisionFrame> frames(p, tiki::topics::vision_frame);
    tiki::dds::Reader<tiki_msg_RefereeState> referee(p, tiki::topics::game_referee);
    tiki::dds::Reader<tiki_msg_FieldGeometry> geometry(p, tiki::topics::vision_geometry);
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
    // The camera positions, and the ball models the vision sends (they replace the configured ones).
    svc.loop().on_data(geometry, [&](auto& samples) {
      for (auto& g : samples) {
        if (!g.valid()) continue;
        world.set_geometry(*g);
        tiki::model::BallParams b = phys.ball;
        tiki::apply_ball_models(b, g->ball_models);
        if (b.acc_slide != s.ball.acc_slide || b.acc_roll != s.ball.acc_roll ||
            b.k_switch != s.ball.k_switch) {
          spdlog::info("ball model from the vision: slide {} m/s^2, roll {} m/s^2, k {}", b.acc_slide,
                       b.acc_roll, b.k_switch);
          s.ball = b;
          world.set_ball_params(b);
        }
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
          auto w = world.build(tiki::now_s());
          out.write(*w);
          svc.cycle_done(tiki::now_s() - w->t_capture);
        }
      }
    });
    svc.run();
  });
}
