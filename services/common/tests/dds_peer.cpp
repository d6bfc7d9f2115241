// A second process for the DDS layer tests: writes one kind of sample until it is killed.
//   dds_peer frames            world/state at 100 Hz, frame_id counting up from 1
//   dds_peer geometry          one vision/geometry sample (transient local), then idles
//   dds_peer intent S NAME     decision/intent for robots 0..2 at 50 Hz with ownership strength S;
//                              SIGUSR1 makes it stop writing (but stay alive)
// Prints "ready" on stdout once its writer exists.
#include <signal.h>

#include <atomic>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"

namespace {
std::atomic<bool> g_paused{false};
void on_usr1(int) { g_paused = true; }
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const std::string mode = argv[1];
  tiki::install_shutdown_signals();
  signal(SIGUSR1, on_usr1);
  tiki::dds::Participant participant(0);
  tiki::Loop loop(participant);
  if (mode == "frames") {
    tiki::dds::Writer<tiki_msg_WorldState> w(participant, tiki::topics::world_state);
    std::uint64_t id = 0;
    std::puts("ready");
    std::fflush(stdout);
    loop.every(0.01, [&] {
      tiki_msg_WorldState s{};
      s.frame_id = ++id;
      s.t_state = tiki::now_s();
      tiki_msg_RobotState r{};
      r.id = 3;
      r.pos.x = 1.5;
      tiki::dds::Sample<tiki_msg_WorldState> owned(&tiki_msg_WorldState_desc);
      *owned = s;
      tiki::push(owned->ours, r);
      w.write(*owned);
    });
    loop.run();
  } else if (mode == "geometry") {
    tiki::dds::Writer<tiki_msg_FieldGeometry> w(participant, tiki::topics::vision_geometry);
    tiki::dds::Sample<tiki_msg_FieldGeometry> g(&tiki_msg_FieldGeometry_desc);
    g->field_length = 12.0;
    g->field_width = 9.0;
    tiki_msg_FieldLine line{};
    tiki::set_str(line.name, "TopTouchLine");
    line.p1 = {-6.0, 4.5};
    line.p2 = {6.0, 4.5};
    tiki::push(g->lines, line);
    w.write(*g);
    std::puts("ready");
    std::fflush(stdout);
    loop.run();
  } else if (mode == "intent" && argc >= 4) {
    tiki::dds::WriterOptions opt;
    opt.ownership_strength = std::atoi(argv[2]);
    tiki::dds::Writer<tiki_msg_RobotIntent> w(participant, tiki::topics::decision_intent, opt);
    std::puts("ready");
    std::fflush(stdout);
    loop.every(0.02, [&] {
      if (g_paused) return;
      for (std::uint8_t id = 0; id < 3; ++id) {
        tiki_msg_RobotIntent in{};
        in.robot_id = id;
        in.kind = tiki_msg_INTENT_GO_TO;
        in.t_issued = tiki::now_s();
        tiki::set_str(in.decider, argv[3]);
        w.write(in);
      }
    });
    loop.run();
  } else {
    return 2;
  }
  return 0;
}
