// record_soak [SECONDS]: no message lost over a whole match. A league log of four cameras at 60 Hz
// and the referee at 10 Hz (default 600 s: a 10-minute match) is played in real time by tiki-replay
// onto the league's multicast while tiki-record records it, in a private network namespace; then
// the recording is compared with what was sent: counts, order, bytes, and the longest gap between
// two recorded vision packets (a recorder that stalled would show it). A program, not a test: it
// takes the match's time. Exit status 0 when nothing was lost.
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "camera_log.hpp"
#include "files.hpp"
#include "netns.hpp"
#include "proc.hpp"
#include "tiki/record/log_file.hpp"

using namespace tiki;

int main(int argc, char** argv) {
  if (!test::in_private_netns(argc, argv, TIKI_NETNS_RUN)) return 1;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 600.0;
  const int frames = static_cast<int>(seconds * 60);
  test::TempDir dir;
  const std::string played = dir.path + "/played.log", recorded = dir.path + "/recorded.log";
  const test::CameraLog sent = test::make_camera_log(played, TIKI_FIXTURES_DIR, frames);
  std::printf("record_soak: %.0f s of %d cameras at 60 Hz and the referee at 10 Hz: %zu vision and %zu referee packets\n",
              seconds, test::kLogCameras, sent.vision.size(), sent.referee.size());

  test::Proc rec({TIKI_RECORD_BINARY, "--file=" + recorded}, true);
  if (!rec.wait_line("recording", 20.0)) {
    std::fprintf(stderr, "tiki-record did not start:\n%s\n", rec.output().c_str());
    return 1;
  }
  test::Proc rep({TIKI_REPLAY_BINARY, played, "--speed=1"}, true);
  const auto done = rep.wait_line("messages sent", seconds + 60.0);
  if (!done) {
    std::fprintf(stderr, "tiki-replay did not finish:\n%s\n", rep.output().c_str());
    return 1;
  }
  rep.wait_exit(10.0);
  rec.signal(SIGTERM);
  const bool closed = rec.wait_line("closed", 10.0).has_value() && rec.wait_exit(10.0) == 0;

  record::LogReader r(recorded);
  std::vector<std::vector<std::uint8_t>> vision, referee;
  std::int64_t last = 0, last_vision = 0, gap = 0;
  bool ordered = true;
  while (auto m = r.next()) {
    const bool is_vision = m->type == record::MessageType::Vision2014;
    (is_vision ? vision : referee).push_back(m->data);
    ordered = ordered && m->t_ns >= last;
    last = m->t_ns;
    if (is_vision) {
      if (last_vision != 0) gap = std::max(gap, m->t_ns - last_vision);
      last_vision = m->t_ns;
    }
  }
  const bool whole = vision == sent.vision && referee == sent.referee;
  std::printf("  replay:   %s\n", done->c_str());
  std::printf("  recorded: %zu of %zu vision, %zu of %zu referee packets; %s, %s, %s\n", vision.size(),
              sent.vision.size(), referee.size(), sent.referee.size(), whole ? "byte for byte" : "NOT the packets sent",
              ordered ? "in order" : "OUT OF ORDER", closed && !r.damaged() ? "closed cleanly" : "NOT closed cleanly");
  std::printf("  longest gap between two recorded vision packets: %.1f ms (sent every 16.7 ms per camera)\n",
              static_cast<double>(gap) * 1e-6);
  return whole && ordered && closed && !r.damaged() ? 0 : 1;
}
