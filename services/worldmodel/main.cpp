// tiki-worldmodel: vision/frame (+ game/referee, radio/feedback) -> world/state once per vision cycle.
#include <fmt/format.h>
#include <spdlog/spdlog.h>

#include <cmath>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/physics.hpp"
#include "tiki/common/service.hpp"
#include "tiki/common/team.hpp"
#include "tiki/worldmodel/world_builder.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("worldmodel", "camera frames to one world state in our frame (we attack +x)");
  tiki::worldmodel::Settings s;
  auto& color = cfg.add("our_color", "blue", "-", "our team's colour: blue or yellow");
  cfg.bind("defend_positive_x", s.default_defend_positive_x, "-",
           "our half until the referee says which one we defend");
  cfg.bind("camera_timeout_s", s.camera_timeout_s, "s",
           "a camera frame older than this (vs the newest) is left out");
  cfg.bind("keep_lost_s", s.keep_lost_s, "s", "how long an object not seen is kept");
  cfg.bind("max_prediction_s", s.max_prediction_s, "s",
           "the state is predicted to now, at most this far past the newest frame");
  cfg.bind("robot_noise_m", s.filter.robot_sigma_pos, "m", "position noise of a robot's detection");
  cfg.bind("ball_noise_m", s.filter.ball_sigma_pos, "m", "position noise of the ball's detection");
  cfg.bind("command_latency_s", s.filter.command_latency_s, "s",
           "from a command's issue to its effect on our robot: its set point predicts the robot from then");
  cfg.bind("command_accel_noise", s.filter.command_accel_noise, "m/s^2",
           "what a robot following our set point does beyond it (the filter's process noise then)");
  cfg.bind("measure_latency", s.measure_latency, "-",
           "take off every capture time what our robots' starts say the vision's stamps leave out of its delay");
  cfg.bind("late_window_s", s.filter.late_window_s, "s",
           "a camera frame captured this long before the newest is still fused; older ones are dropped");
  auto& physics = tiki::add_physics_param(cfg);
  return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    s.our_color = tiki::team_color(color());
    s.set_physics(tiki::load_physics(physics()));
    tiki::worldmodel::WorldBuilder world(s);

    auto& p = svc.participant();
    tiki::dds::Reader<tiki_msg_VisionFrame> frames(p, tiki::topics::vision_frame);
    tiki::dds::Reader<tiki_msg_RefereeState> referee(p, tiki::topics::game_referee);
    tiki::dds::Reader<tiki_msg_FieldGeometry> geometry(p, tiki::topics::vision_geometry);
    tiki::dds::Reader<tiki_msg_RobotFeedback> feedback(p, tiki::topics::radio_feedback);
    tiki::dds::Reader<tiki_msg_RobotCommand> commands(p, tiki::topics::control_command);
    tiki::dds::Writer<tiki_msg_WorldState> out(p, tiki::topics::world_state);

    bool flipped = world.flipped();
    tiki::model::BallParams logged = world.ball_params();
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
    svc.loop().on_data(geometry, [&](auto& samples) {
      for (auto& g : samples) {
        if (!g.valid() || !world.set_geometry(*g)) continue;
        const auto& b = world.ball_params();
        spdlog::info("ball model from the vision: slide {} m/s^2, roll {} m/s^2, k {}; chip dampings "
                     "{} / {} / {}", b.acc_slide, b.acc_roll, b.k_switch, b.chip_damping_xy_first,
                     b.chip_damping_xy_others, b.chip_damping_z);
      }
    });
    svc.loop().on_data(feedback, [&](auto& samples) {
      for (auto& f : samples) {
        if (f.valid()) world.set_feedback(*f);
      }
    });
    tiki::BadInput bad("worldmodel");
    svc.loop().on_data(commands, [&](auto& samples) {
      for (auto& c : samples) {
        if (c.valid() && !world.set_command(*c)) {
          bad.drop("command", fmt::format("robot {}: an unknown id or a value that is not a number", c->robot_id));
        }
      }
    });
    std::uint64_t late = 0;
    std::uint64_t starts_told = 0, rejected_told = 0;
    // The delays on system/status (and in world/state), each time a start of ours was measured.
    const auto tell_latency = [&](const tiki_msg_Latency& l) {
      const auto rejected = world.latency().rejected();
      if (l.starts == starts_told && rejected == rejected_told) return;
      const bool first = l.starts <= tiki::worldmodel::LatencyEstimator::kKept || l.starts % 50 == 0;
      if (l.starts != starts_told) {
        const auto text = fmt::format("vision {:.0f} ms ({:.0f} ms more than stamped), loop {:.0f} ms, from {} starts of ours",
                                      l.vision * 1e3, l.stamp_error * 1e3, l.loop * 1e3, l.starts);
        svc.set_note(text);
        if (first) spdlog::info("latency: {} ({} starts not read)", text, rejected);
      } else if (rejected <= 10 || rejected % 50 == 0) {
        spdlog::info("latency: a start of ours not read: its detections left its set points' path ({} so far)", rejected);
      }
      starts_told = l.starts;
      rejected_told = rejected;
    };
    svc.loop().on_data(frames, [&](auto& samples) {
      for (auto& f : samples) {
        if (!f.valid()) continue;
        const bool cycle = world.add_frame(*f);
        for (; late < world.late_dropped(); ++late) {
          bad.drop("late frame", fmt::format("camera {}: captured more than {} s before the newest frame",
                                             f->camera_id, s.filter.late_window_s));
        }
        if (cycle) {
          auto w = world.build(tiki::now_s());
          out.write(*w);
          tell_latency(w->latency);
          svc.cycle_done(tiki::now_s() - w->t_capture);
          const auto& b = world.ball_params();
          if (std::abs(b.acc_roll - logged.acc_roll) > 0.05 * logged.acc_roll ||
              std::abs(b.acc_slide - logged.acc_slide) > 0.05 * logged.acc_slide) {
            spdlog::info("ball decelerations now: slide {:.2f}, roll {:.3f} m/s^2 (estimated from {} and {} "
                         "windows of the vision)", b.acc_slide, b.acc_roll, world.ball_estimator().slide_fits(),
                         world.ball_estimator().roll_fits());
            logged = b;
          }
        }
      }
    });
    svc.run();
  });
}
