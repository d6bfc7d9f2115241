// Every process of a team dies in turn during play (kill -9: it says nothing), in a private network
// namespace, on the match stack: the robots get a stop within 100 ms of their last command (the
// radio's watchdog; the robots' own when the radio itself dies), the launcher restarts the process
// and play resumes within 2 s, and no other process dies meanwhile. What the robots execute is the
// simulator's: sim/truth says whether each robot's command in effect is a stop.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>

#include <algorithm>
#include <cstdio>
#include <map>
#include <optional>
#include <regex>
#include <string>
#include <vector>

#include "files.hpp"
#include "proc.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/common/seq.hpp"

using namespace tiki;

namespace {

// What the test sees of blue (domain 1) and of the field (domain 0), with the host's arrival times.
struct Watch {
  dds::Participant field{0}, blue{1};
  dds::Reader<tiki_msg_SimTruth> truth{field, topics::sim_truth};
  dds::Reader<tiki_msg_RobotCommand> commands{blue, topics::control_command};
  dds::Reader<tiki_msg_ServiceStatus> status{blue, topics::system_status};
  Loop loop{blue};
  struct Truth {
    double t;       // host s, when the simulator wrote it
    bool all_stop;  // every blue robot's command in effect is a stop
  };
  std::vector<Truth> truths;
  std::vector<double> moving_commands;  // arrivals of blue commands that ask for anything but a stop
  std::map<std::string, tiki_msg_ServiceStatus> statuses;  // the newest, by instance

  Watch() {
    loop.on_data(truth, [this](std::vector<dds::Sample<tiki_msg_SimTruth>>& samples) {
      for (auto& s : samples) {
        if (!s.valid()) continue;
        bool all_stop = true;
        for (const auto& r : view(s->robots)) {
          if (r.team == tiki_msg_TEAM_BLUE && !r.commanded_stop) all_stop = false;
        }
        truths.push_back({s->t, all_stop});
      }
    });
    loop.on_data(commands, [this](std::vector<dds::Sample<tiki_msg_RobotCommand>>& samples) {
      for (auto& s : samples) {
        if (s.valid() && (s->vel_forward != 0 || s->vel_left != 0 || s->vel_angular != 0 ||
                          s->kick_speed > 0 || s->dribbler > 0)) {
          moving_commands.push_back(now_s());
        }
      }
    });
    loop.on_data(status, [this](std::vector<dds::Sample<tiki_msg_ServiceStatus>>& samples) {
      for (auto& s : samples) {
        if (s.valid()) statuses[str(s->instance)] = *s;
      }
    });
  }
  bool running(const std::string& who) const {
    const auto it = statuses.find(who);
    return it != statuses.end() && it->second.state == tiki_msg_SERVICE_RUNNING;
  }
  bool playing() const { return !truths.empty() && !truths.back().all_stop; }
  // The robots were told to move all through the last s seconds.
  bool playing_for(double s) const {
    if (truths.empty() || truths.front().t > now_s() - s) return false;
    return std::none_of(truths.rbegin(), truths.rend(), [&](const Truth& x) { return x.t > now_s() - s && x.all_stop; });
  }
  // The first truth written after t whose all_stop is `stop`, if any.
  std::optional<double> first_after(double t, bool stop) const {
    for (const auto& s : truths) {
      if (s.t > t && s.all_stop == stop) return s.t;
    }
    return std::nullopt;
  }
  // The newest moving command that arrived before t.
  double last_moving_before(double t) const {
    const auto it = std::lower_bound(moving_commands.begin(), moving_commands.end(), t);
    return it == moving_commands.begin() ? -1.0 : *std::prev(it);
  }
};

const std::vector<std::string> kBlue = {"blue-viewer",     "blue-vision",   "blue-referee",
                                        "blue-worldmodel", "blue-passsearch", "blue-decision",
                                        "blue-skills",     "blue-radio"};
// Their death cuts the commands (or, the radio's, the packets): the robots must stop.
bool cuts_commands(const std::string& who) {
  return who == "blue-vision" || who == "blue-worldmodel" || who == "blue-skills" || who == "blue-radio";
}

}  // namespace

TEST(CrashRestart, EveryTeamProcessKilledDuringPlayStopsTheRobotsAndIsBackWithin2s) {
  test::TempDir dir;
  // The match stack, its halves long enough for every kill; the truth at every simulator step.
  test::Proc launch({std::string(TIKI_BIN_DIR) + "/tiki-launch", TIKI_MATCH_STACK, "--duration", "0", "--log_dir",
                     dir.path, "--table_period_s", "60", "--extra_args",
                     "gc:--half_s=600;sim:--truth_rate_hz=200"},
                    true);
  Watch w;
  ASSERT_TRUE(w.loop.run_until(
      [&] {
        return w.playing() &&
               std::all_of(kBlue.begin(), kBlue.end(), [&](const std::string& n) { return w.running(n); });
      },
      90))
      << "blue never played; logs in " << dir.path;

  for (const auto& who : kBlue) {
    SCOPED_TRACE(who);
    // Kill it while the robots play, and have played for a second.
    ASSERT_TRUE(w.loop.run_until([&] { return w.playing_for(1.0) && w.running(who); }, 30));
    const auto pid = static_cast<pid_t>(w.statuses[who].pid);
    const double killed = now_s();
    ASSERT_EQ(kill(pid, SIGKILL), 0) << "pid " << pid;

    // Back: the launcher restarted it, it runs, and the robots are told to move again.
    std::optional<double> back, stopped, resumed;
    w.loop.run_until(
        [&] {
          if (!back && w.running(who) && static_cast<pid_t>(w.statuses[who].pid) != pid) back = now_s();
          stopped = w.first_after(killed, true);
          resumed = w.first_after(stopped.value_or(killed), false);
          return back && resumed && (!cuts_commands(who) || stopped);
        },
        5);
    ASSERT_TRUE(back.has_value()) << "not restarted";
    ASSERT_TRUE(resumed.has_value()) << "the robots were not told to move again";
    const double back_s = std::max(*back, *resumed) - killed;
    RecordProperty(who + "_back_ms", static_cast<int>(back_s * 1000));
    EXPECT_LT(back_s, 2.0) << "restarted after " << *back - killed << " s, robots moving after "
                           << *resumed - killed << " s";
    if (cuts_commands(who)) {
      ASSERT_TRUE(stopped.has_value()) << "the robots were never stopped";
    }
    // Stopped: from the robots' last command (the radio's death: the last packet, at the kill).
    if (stopped) {
      const double from = who == "blue-radio" ? killed : std::max(killed - 0.1, w.last_moving_before(*stopped));
      const double stop_s = *stopped - from;
      RecordProperty(who + "_stop_ms", static_cast<int>(stop_s * 1000));
      // The robots' own watchdog (the simulator's, as the firmware's) counts 0.1 s in its steps.
      EXPECT_LE(stop_s, who == "blue-radio" ? 0.1 + 0.006 : 0.1);
      std::printf("%-16s stop after %5.1f ms, back after %4.2f s\n", who.c_str(), stop_s * 1000, back_s);
    } else {
      std::printf("%-16s play went on, back after %4.2f s\n", who.c_str(), back_s);
    }
  }

  // Only what was killed died: the launcher's last line counts one restart a kill.
  launch.signal(SIGTERM);
  const auto exit_status = launch.wait_exit(30);
  ASSERT_TRUE(exit_status.has_value());
  std::smatch m;
  const std::string& out = launch.output();
  ASSERT_TRUE(std::regex_search(out, m, std::regex(R"(stack match stopped: (\d+) processes, (\d+) restarts)")))
      << out;
  EXPECT_EQ(std::stoi(m[2]), static_cast<int>(kBlue.size())) << out;
}
