// Closed loop on tiki-sim's world (sim_loop.hpp): catching a pass, intercepting a rolling ball
// (across the field and before it leaves over a touch line), dribbling within the rules' metre.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "sim_loop.hpp"
#include "tiki/model/rules.hpp"

using namespace tiki;
using skills::testing::intent;
using skills::testing::place_ball;
using skills::testing::roll_ball;
using skills::testing::SimLoop;
using skills::testing::state_of;
using model::Vec2;

namespace {

constexpr double kDeg = std::numbers::pi / 180;

// The ball at robot `id`'s front and moving with it (the dribbler holds it).
bool held(const sim::World& w, int id) {
  const sim::Robot* r = w.find(sim::Team::Blue, id);
  const double reach = w.config().robot.ball_at_dribbler(w.config().ball.radius);
  return r != nullptr && model::distance(r->pos, w.ball().pos) < reach + 0.02 &&
         (w.ball().vel - r->vel).norm() < 0.3;
}

// INTERCEPT for robot 4 over `seconds`: the farthest the ball got towards the +y touch line.
double intercept_for(SimLoop& loop, double seconds) {
  double farthest = -1e9;
  loop.run(seconds, [](skills::FrameCommands& f, double now) {
    f.set_intent(intent(4, tiki_msg_INTENT_INTERCEPT, 0, 0, now));
  }, [&](const sim::World& w) {
    farthest = std::max(farthest, w.ball().pos.y);
    return true;
  });
  return farthest;
}

}  // namespace

TEST(BallSkillsSim, AReceiverCatchesAFourMetrePerSecondPassFromThreeMetres) {
  // Passes from five directions into a receiver standing at the point, facing elsewhere.
  for (const double from_deg : {0.0, 40.0, -40.0, 80.0, -80.0}) {
    SimLoop loop;
    const Vec2 at{1.0, 0.5};
    loop.world().add_robot(sim::Team::Blue, 3, at, 1.5);
    const Vec2 from = at + Vec2{-1, 0}.rotated(from_deg * kDeg) * 3.0;
    place_ball(loop.world(), from);
    bool passed = false;
    loop.run(3.0, [&](skills::FrameCommands& f, double now) {
      if (!passed && loop.world().time() > 0.5) {  // the receiver has turned to the ball
        roll_ball(loop.world(), from, (at - from).unit() * 4.0);
        passed = true;
      }
      f.set_intent(intent(3, tiki_msg_INTENT_RECEIVE, at.x, at.y, now));
    });
    EXPECT_TRUE(held(loop.world(), 3)) << "from " << from_deg << " degrees: ball at the front at the end";
    EXPECT_EQ(state_of(loop, 3).phase, tiki_msg_SKILL_RECEIVED) << from_deg;
    EXPECT_LT(model::distance(loop.world().ball().pos, at), 1.5) << "caught near the point";
    std::printf("pass from %+.0f degrees: held %d, ball %.2f m from the point\n", from_deg,
                held(loop.world(), 3) ? 1 : 0, model::distance(loop.world().ball().pos, at));
  }
}

TEST(BallSkillsSim, AReceiverCatchesAPassAimedBesideItWithItsFront) {
  // A quick pass a little off (4 m/s from 2 m, 8 cm beside the receive point: more than the
  // dribbler's half width): the receiver gets onto the ball's line while it gives way, so the
  // ball meets the front, not the side it would bounce off.
  for (const double from_deg : {0.0, 40.0, -40.0}) {
    for (const double beside : {0.08, -0.08}) {
      SimLoop loop;
      const Vec2 at{1.0, 0.5};
      loop.world().add_robot(sim::Team::Blue, 3, at, 1.5);
      const Vec2 dir = Vec2{1, 0}.rotated(from_deg * kDeg);
      const Vec2 from = at - dir * 2.0;
      place_ball(loop.world(), from);
      bool passed = false;
      loop.run(3.0, [&](skills::FrameCommands& f, double now) {
        if (!passed && loop.world().time() > 0.5) {
          const Vec2 aim = at + Vec2{-dir.y, dir.x} * beside;
          roll_ball(loop.world(), from, (aim - from).unit() * 4.0);
          passed = true;
        }
        f.set_intent(intent(3, tiki_msg_INTENT_RECEIVE, at.x, at.y, now));
      });
      EXPECT_TRUE(held(loop.world(), 3)) << "from " << from_deg << " degrees, " << beside << " m beside";
      std::printf("pass from %+.0f degrees %+.2f m beside: held %d, ball %.2f m from the point\n",
                  from_deg, beside, held(loop.world(), 3) ? 1 : 0,
                  model::distance(loop.world().ball().pos, at));
    }
  }
}

TEST(BallSkillsSim, AReceiverKeepsToTheBallsLineWhileAnOpponentRunsPastBehindIt) {
  // A 5 m/s pass while an opponent crosses 0.9 m behind the receiver at 2.4 m/s (as in a match):
  // the receiver gives way along the ball's line and catches it; it does not shy sideways from
  // the opponent (which would put the ball onto its side and over a touch line).
  for (const double late : {-0.2, 0.0, 0.2}) {
    SimLoop loop;
    const Vec2 at{1.0, 0.5};
    loop.world().add_robot(sim::Team::Blue, 3, at, 0.0);
    loop.world().add_robot(sim::Team::Yellow, 1, {2.85, -2.1 - 2.4 * late}, 1.9);
    const Vec2 from = at - Vec2{3.0, 0.0};
    place_ball(loop.world(), from);
    bool passed = false;
    loop.run(3.0, [&](skills::FrameCommands& f, double now) {
      if (!passed && loop.world().time() > 0.5) {
        roll_ball(loop.world(), from, {5.0, 0.0});
        passed = true;
      }
      f.set_intent(intent(3, tiki_msg_INTENT_RECEIVE, at.x, at.y, now));
      sim::RobotCommand rc;  // theirs runs across, whatever ours does
      rc.frame = sim::RobotCommand::Frame::Global;
      rc.v1 = -0.8;
      rc.v2 = 2.4;
      loop.world().command(*loop.world().find(sim::Team::Yellow, 1), rc);
    });
    EXPECT_TRUE(held(loop.world(), 3)) << "opponent " << late << " s later";
    EXPECT_LT(std::fabs(loop.world().ball().pos.y - at.y), 0.15) << "held on the pass line";
    std::printf("opponent %+.1f s later: held %d, ball %.2f m from the point, %.3f m off the pass line\n",
                late, held(loop.world(), 3) ? 1 : 0, model::distance(loop.world().ball().pos, at),
                std::fabs(loop.world().ball().pos.y - at.y));
  }
}

TEST(BallSkillsSim, ABallRollingAcrossIsInterceptedAndHeld) {
  // 2.6 m/s across the field towards a touch line, the robot 1.5 m off its line: it is there
  // first, catches it and holds it, inside the field.
  const model::Field field = model::Field::division_a();
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 4, {0.5, -1.5}, 0.0);
  roll_ball(loop.world(), {-2.0, -1.5}, {2.0, 1.6});
  const double farthest = intercept_for(loop, 5.0);
  std::printf("intercepted at (%.2f, %.2f)\n", loop.world().ball().pos.x, loop.world().ball().pos.y);
  EXPECT_TRUE(held(loop.world(), 4));
  EXPECT_EQ(state_of(loop, 4).phase, tiki_msg_SKILL_RECEIVED);
  EXPECT_LT(farthest, field.half_width());
}

TEST(BallSkillsSim, ABallRollingTowardsATouchLineIsCaughtBeforeIt) {
  // The loose balls of a match: rolling out at 2 m/s (3.9 m from the line), the robot behind and
  // beside its path.
  const model::Field field = model::Field::division_a();
  for (const Vec2 start : {Vec2{-1.5, 2.0}, Vec2{1.5, 2.2}, Vec2{0.2, 3.6}}) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 4, start, 0.0);
    roll_ball(loop.world(), {-0.5, 1.0}, Vec2{0.5, 1.0}.unit() * 2.0);
    const double farthest = intercept_for(loop, 4.0);
    EXPECT_LT(farthest + loop.world().config().ball.radius, field.half_width())
        << "from (" << start.x << ", " << start.y << "): never over the touch line";
    EXPECT_TRUE(held(loop.world(), 4)) << start.x << ", " << start.y;
  }
}

TEST(BallSkillsSim, DribblingStopsBeforeTheRulesMetre) {
  // Asked to carry the ball 2 m: the ball is never more than 1 m from where the robot took it
  // while they touch, and the skill says it let go.
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 5, {-0.5, 0.0}, 0.0);
  place_ball(loop.world(), {0.0, 0.0});
  bool touching = false;
  Vec2 from;
  double farthest = 0;
  bool let_go = false;
  loop.run(6.0, [&](skills::FrameCommands& f, double now) {
    f.set_intent(intent(5, tiki_msg_INTENT_DRIBBLE_TO, 2.0, 0.5, now));
    if (!loop.last().states.empty()) {
      const auto& st = state_of(loop, 5);
      let_go = let_go || (st.phase == tiki_msg_SKILL_DONE && std::string(st.note).find("let go") != std::string::npos);
    }
  }, [&](const sim::World& w) {
    const bool now_touching = w.find(sim::Team::Blue, 5)->ball_contact;
    if (now_touching && !touching) from = w.ball().pos;
    if (now_touching) farthest = std::max(farthest, model::distance(w.ball().pos, from));
    touching = now_touching;
    return true;
  });
  EXPECT_GT(farthest, 0.5) << "it did dribble";
  EXPECT_LT(farthest, model::rules::kMaxDribbleDistance);
  EXPECT_TRUE(let_go) << "DONE: let go before the limit";
  std::printf("dribbled %.2f m in one contact\n", farthest);
}
