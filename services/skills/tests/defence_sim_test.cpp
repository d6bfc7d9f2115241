// Closed loop on tiki-sim's world (sim_loop.hpp): a marker on the pass line of a moving opponent
// and in the way of a pass to it, a defender blocking shots without entering our defense area,
// the paper's drag opening the pass line on a marker that follows.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <deque>
#include <string>

#include "sim_loop.hpp"

using namespace tiki;
using skills::testing::intent;
using skills::testing::place_ball;
using skills::testing::roll_ball;
using skills::testing::SimLoop;
using skills::testing::to_rect;
using model::Vec2;

namespace {

// Drives yellow robot `id` towards p (global frame, the simulator's own limits apply).
void drive_to(sim::World& w, int id, Vec2 p, double gain = 4.0, double top = 3.0) {
  sim::Robot* r = w.find(sim::Team::Yellow, id);
  Vec2 v = (p - r->pos) * gain;
  if (v.norm() > top) v = v.unit() * top;
  sim::RobotCommand c;
  c.frame = sim::RobotCommand::Frame::Global;
  c.v1 = v.x;
  c.v2 = v.y;
  w.command(*r, c);
}

}  // namespace

TEST(DefenceSim, AMarkerStaysOnThePassLineOfAMovingOpponent) {
  // The opponent runs across our half at up to 2 m/s, turning back after 2 s; the ball lies still
  // at midfield. After the first 1.5 s (catching up), the marker keeps within 0.15 m of the line.
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 6, {-2.0, -2.0}, 0.0);
  loop.world().add_robot(sim::Team::Yellow, 2, {-3.0, -2.0}, 0.0);
  const Vec2 ball{0.0, 0.5};
  place_ball(loop.world(), ball);
  int frames = 0, on_line = 0;
  loop.run(4.0, [&](skills::FrameCommands& f, double now) {
    const double t = loop.world().time();
    drive_to(loop.world(), 2, {-3.0, t < 2.0 ? 2.0 : -1.0}, 2.0, 2.0);
    auto in = intent(6, tiki_msg_INTENT_MARK, 0, 0, now);
    const Vec2 o = loop.world().find(sim::Team::Yellow, 2)->pos;
    in.target = {o.x + (ball - o).unit().x * 0.4, o.y + (ball - o).unit().y * 0.4};  // 0.4 m off
    in.opponent_id = 2;
    in.mark_mode = tiki_msg_MARK_PASS;
    f.set_intent(in);
    if (t > 1.5) {
      ++frames;
      const Vec2 m = loop.world().find(sim::Team::Blue, 6)->pos;
      on_line += model::distance_to_segment(m, o, ball) < 0.15 ? 1 : 0;
    }
  });
  std::printf("marker within 0.15 m of the pass line in %d of %d frames\n", on_line, frames);
  EXPECT_GT(on_line, 0.85 * frames);
}

TEST(DefenceSim, AMarkerBlocksAPassToItsOpponent) {
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 6, {-2.0, 0.0}, 0.0);
  loop.world().add_robot(sim::Team::Yellow, 2, {-3.0, -1.0}, 0.0);
  const Vec2 from{1.0, 1.5};
  place_ball(loop.world(), from);
  bool passed = false;
  double nearest = 1e9;  // m, ball to the opponent
  loop.run(3.5, [&](skills::FrameCommands& f, double now) {
    if (!passed && loop.world().time() > 1.5) {  // the marker is on the line
      const Vec2 o = loop.world().find(sim::Team::Yellow, 2)->pos;
      roll_ball(loop.world(), from, (o - from).unit() * 4.0);
      passed = true;
    }
    auto in = intent(6, tiki_msg_INTENT_MARK, 0, 0, now);
    in.opponent_id = 2;
    f.set_intent(in);
  }, [&](const sim::World& w) {
    nearest = std::min(nearest, model::distance(w.ball().pos, w.find(sim::Team::Yellow, 2)->pos));
    return true;
  });
  EXPECT_GT(nearest, 0.2) << "the pass never reached the opponent";
  const sim::Robot* m = loop.world().find(sim::Team::Blue, 6);
  // At its feet: a 4 m/s pass met standing bounces off the bar and stops within a few centimetres.
  EXPECT_LT(model::distance(m->pos, loop.world().ball().pos), 0.25) << "the marker has it";
}

TEST(DefenceSim, ADefenderBlocksShotsBesideItWithoutEnteringOurArea) {
  // A defender on our area's line in front of the goal (no keeper); shots at 5 m/s
  // from 2.6 m aimed into the goal so that they cross the defenders' line up to 0.4 m beside it.
  const model::Field field = model::Field::division_a();
  const auto area = field.our_defense_area();
  int blocked = 0;
  for (const double beside : {-0.4, -0.2, 0.0, 0.2, 0.4}) {
    SimLoop loop;
    const Vec2 stand{area.max.x + 0.15, 0.1};
    loop.world().add_robot(sim::Team::Blue, 1, stand, 0.0);
    const Vec2 from{-1.5, 0.4};
    const Vec2 through{stand.x, stand.y + beside};
    const Vec2 aim = from + (through - from) * ((field.our_goal().x - from.x) / (through.x - from.x));
    ASSERT_LT(std::fabs(aim.y), field.goal_width / 2);
    place_ball(loop.world(), from);
    bool shot = false, scored = false;
    double deepest = -1e9;  // m the body got into our area (> 0: inside)
    loop.run(3.0, [&](skills::FrameCommands& f, double now) {
      if (!shot && loop.world().time() > 1.0) {
        roll_ball(loop.world(), from, (aim - from).unit() * 5.0);
        shot = true;
      }
      f.set_intent(intent(1, tiki_msg_INTENT_DEFEND, stand.x, stand.y, now));
    }, [&](const sim::World& w) {
      deepest = std::max(deepest, w.config().robot.radius - to_rect(w.robots().front().pos, area));
      scored = scored || w.in_goal(w.ball().pos);
      return true;
    });
    EXPECT_LT(deepest, 0.0) << beside << ": the body stays out of our area";
    blocked += scored ? 0 : 1;
    std::printf("shot %.2f m beside the defender: %s, body %.3f m from the area\n", beside,
                scored ? "scored" : "blocked", -deepest);
  }
  EXPECT_EQ(blocked, 5);
}

TEST(DefenceSim, DragOpensHalfAMetreOnAFollowerThatMirrorsIt) {
  // The follower stands 0.6 m from our robot towards the ball and keeps there, seeing our robot
  // 0.1 s late (the other team's vision and decision) and driving there at the robots' limits.
  // Opened: the follower's distance from the pass line, ball to our robot, once our robot turned
  // back to the receive point (standing still there: about 0.02 m).
  SimLoop loop;
  const Vec2 at{2.0, -1.0}, ball{-1.0, 1.0};
  loop.world().add_robot(sim::Team::Blue, 7, at, 0.0);
  const Vec2 mark0 = at + (ball - at).unit() * 0.6;
  loop.world().add_robot(sim::Team::Yellow, 3, mark0 + Vec2{0.02, 0.03}, 0.0);
  place_ball(loop.world(), ball);
  std::deque<Vec2> seen;  // our robot's positions, one per frame
  double opened = 0;
  bool dragged = false, turned = false;  // the skill said it dragged, then that it turned back
  loop.run(4.0, [&](skills::FrameCommands& f, double now) {
    seen.push_back(loop.world().find(sim::Team::Blue, 7)->pos);
    if (seen.size() > 6) seen.pop_front();
    const Vec2 late = seen.front();
    drive_to(loop.world(), 3, late + (ball - late).unit() * 0.6);
    auto in = intent(7, tiki_msg_INTENT_DRAG, at.x, at.y, now);
    in.opponent_id = 3;
    f.set_intent(in);
    const Vec2 p = loop.world().find(sim::Team::Blue, 7)->pos;
    const Vec2 o = loop.world().find(sim::Team::Yellow, 3)->pos;
    if (!loop.last().states.empty()) {
      const bool dragging = std::string(skills::testing::state_of(loop, 7).note).rfind("drag:", 0) == 0;
      dragged = dragged || dragging;
      turned = turned || (dragged && !dragging);
    }
    if (turned) opened = std::max(opened, model::distance_to_segment(o, ball, p));
  });
  std::printf("drag: the follower %.2f m off the pass line\n", opened);
  EXPECT_TRUE(turned);
  EXPECT_GE(opened, 0.5);
}
