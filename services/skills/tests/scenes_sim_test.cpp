// Closed loop on tiki-sim's world (sim_loop.hpp): 1,000 random scenes of Division A, 11 of ours
// sent to random places among 11 opponents, with the planned motion watched against the issue's
// bar: no robot of ours touches another robot, none enters a defense area it may not (their area
// with the rules' margin, ours at all: no keeper here) or leaves the floor. The opponents stand
// in the first half of the scenes and cross the field at up to 1.5 m/s in the second (straight
// lines, whatever ours do: the planner predicts them from their velocity; where one drives into
// a robot of ours standing or slower than it, the contact is theirs and not counted).
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <vector>

#include "sim_loop.hpp"

using namespace tiki;
using skills::testing::intent;
using skills::testing::SimLoop;
using skills::testing::to_rect;
using model::Vec2;

namespace {

constexpr int kScenes = 1000;
constexpr int kPerTeam = 11;
constexpr double kSeconds = 2.0;  // s of each scene (a robot covers about 4 m)
constexpr double kApart = 0.4;    // m between any two robots' starts and ours' targets

struct Tally {
  int contacts = 0;      // ours touched a robot, ours moving towards it
  int theirs = 0;        // an opponent drove into ours (not counted against the planner)
  int area_entries = 0;  // simulation steps with a body of ours inside a forbidden area
  int off_floor = 0;     // steps with a robot of ours off the floor
  double closest_ours = 1e9, closest_theirs = 1e9;  // m, a body of ours to each area
};

}  // namespace

TEST(ScenesSim, AThousandRandomScenesWithTwentyTwoRobotsNoHitNoForbiddenArea) {
  std::mt19937 rng(1015);
  std::uniform_real_distribution<double> ux(-5.6, 5.6), uy(-4.3, 4.3), uv(-1.5, 1.5);
  Tally t;
  for (int scene = 0; scene < kScenes; ++scene) {
    SimLoop loop;
    const model::Field f = loop.world().config().field;
    const skills::Settings& s = loop.settings;
    const auto theirs_area = f.their_defense_area(), ours_area = f.our_defense_area();
    // Random places: outside both areas (with room), apart from each other.
    std::vector<Vec2> used;
    auto pick = [&] {
      for (;;) {
        const Vec2 p{ux(rng), uy(rng)};
        if (to_rect(p, theirs_area) < s.robot.radius + s.defense_margin + 0.05) continue;
        if (to_rect(p, ours_area) < s.robot.radius + 0.05) continue;
        bool free = true;
        for (const Vec2& q : used) free = free && model::distance(p, q) > kApart;
        if (!free) continue;
        used.push_back(p);
        return p;
      }
    };
    std::vector<Vec2> targets;
    for (int i = 0; i < kPerTeam; ++i) loop.world().add_robot(sim::Team::Blue, i, pick(), 0.0);
    for (int i = 0; i < kPerTeam; ++i) loop.world().add_robot(sim::Team::Yellow, i, pick(), 3.14);
    for (int i = 0; i < kPerTeam; ++i) targets.push_back(pick());
    std::vector<Vec2> their_vel(kPerTeam);
    if (scene >= kScenes / 2) {
      for (Vec2& v : their_vel) v = {uv(rng), uv(rng)};
    }
    sim::Ball ball;
    ball.pos = {0.0, f.half_width() + 0.1};  // out of the way
    loop.world().set_ball(ball);
    std::vector<std::pair<int, int>> touching;  // pairs in contact last step (one count per contact)
    loop.run(kSeconds, [&](skills::FrameCommands& fc, double now) {
      for (int i = 0; i < kPerTeam; ++i) fc.set_intent(intent(i, tiki_msg_INTENT_GO_TO, targets[i].x, targets[i].y, now));
      for (int i = 0; i < kPerTeam; ++i) {
        sim::RobotCommand rc;
        rc.frame = sim::RobotCommand::Frame::Global;
        rc.v1 = their_vel[i].x;
        rc.v2 = their_vel[i].y;
        loop.world().command(*loop.world().find(sim::Team::Yellow, i), rc);
      }
    }, [&](const sim::World& w) {
      const auto& rs = w.robots();
      const double body = 2 * w.config().robot.radius;
      const auto floor = f.playing_area().grown(f.boundary - s.robot.radius + 0.01);
      std::vector<std::pair<int, int>> now_touching;
      for (std::size_t i = 0; i < rs.size(); ++i) {
        if (rs[i].team != sim::Team::Blue) continue;
        const double in_theirs = to_rect(rs[i].pos, theirs_area) - s.robot.radius;
        const double in_ours = to_rect(rs[i].pos, ours_area) - s.robot.radius;
        t.closest_ours = std::min(t.closest_ours, in_ours);
        t.closest_theirs = std::min(t.closest_theirs, in_theirs);
        if (in_theirs < s.defense_margin - 0.02 || in_ours < 0) {
          if (t.area_entries++ == 0) {
            std::printf("scene %d: ours %d at (%.2f, %.2f) in %s defense area at %.2f s\n", scene, rs[i].id,
                        rs[i].pos.x, rs[i].pos.y, in_ours < 0 ? "our" : "their", w.time());
          }
        }
        if (!floor.contains(rs[i].pos)) ++t.off_floor;
        for (std::size_t j = 0; j < rs.size(); ++j) {
          if (j == i || (rs[j].team == sim::Team::Blue && j < i)) continue;
          const Vec2 d = rs[j].pos - rs[i].pos;
          if (d.norm() > body + 0.005) continue;
          const auto key = std::make_pair(static_cast<int>(i), static_cast<int>(j));
          now_touching.push_back(key);
          if (std::find(touching.begin(), touching.end(), key) != touching.end()) continue;
          const Vec2 n = d.unit();
          const double ours_in = rs[i].vel.dot(n), theirs_in = -rs[j].vel.dot(n);
          // Ours standing while the other came: the other's contact. Two of ours: both ours.
          if (rs[j].team == sim::Team::Yellow && theirs_in > ours_in) {
            ++t.theirs;
          } else {
            ++t.contacts;
            std::printf("scene %d: ours %d touched %s %d at %.2f s (closing %.2f m/s)\n", scene, rs[i].id,
                        rs[j].team == sim::Team::Blue ? "ours" : "theirs", rs[j].id, w.time(), ours_in + theirs_in);
          }
        }
      }
      touching = std::move(now_touching);
      return true;
    });
  }
  std::printf("%d scenes of %d robots: contacts by ours %d, by opponents driving into ours %d; steps in a "
              "forbidden area %d (closest body to our area %.3f m, to theirs %.3f m); off the floor %d\n",
              kScenes, 2 * kPerTeam, t.contacts, t.theirs, t.area_entries, t.closest_ours, t.closest_theirs,
              t.off_floor);
  EXPECT_EQ(t.contacts, 0);
  EXPECT_EQ(t.area_entries, 0);
  EXPECT_EQ(t.off_floor, 0);
}
