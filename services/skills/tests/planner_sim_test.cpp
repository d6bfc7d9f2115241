// Closed loop on tiki-sim's world (sim_loop.hpp), among robots: through a wall of standing
// opponents, two of ours swapping places, an opponent driving at ours head-on, along the
// boundary past robots standing there.
#include <gtest/gtest.h>

#include <cmath>

#include "sim_loop.hpp"
#include "tiki/model/rules.hpp"

using namespace tiki;
using skills::testing::intent;
using skills::testing::SimLoop;
using model::Vec2;

namespace {

// The closest two robots' centres came and the closing speed along their line when they did
// touch (the crash rule's figure; 0 when they never touched).
struct Contact {
  double closest = 1e9;
  double closing_at_contact = 0;
  int contacts = 0;
};

void watch_contacts(const sim::World& w, Contact& c, bool ours_only = false) {
  const auto& rs = w.robots();
  const double body = 2 * w.config().robot.radius;
  for (std::size_t i = 0; i < rs.size(); ++i) {
    for (std::size_t j = i + 1; j < rs.size(); ++j) {
      if (rs[i].team != sim::Team::Blue && rs[j].team != sim::Team::Blue) continue;
      if (ours_only && rs[i].team != rs[j].team) continue;
      const Vec2 d = rs[j].pos - rs[i].pos;
      const double dist = d.norm();
      c.closest = std::min(c.closest, dist);
      if (dist < body + 0.005) {
        ++c.contacts;
        c.closing_at_contact = std::max(c.closing_at_contact, (rs[i].vel - rs[j].vel).dot(d / dist));
      }
    }
  }
}

void place_ball(sim::World& w, Vec2 p) {
  sim::Ball b;
  b.pos = p;
  w.set_ball(b);
}

}  // namespace

TEST(PlannerSim, ThroughAWallOfStandingOpponentsWithoutTouchingAny) {
  for (const double y0 : {0.0, 0.9}) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 1, {-3.0, y0}, 0.0);
    for (int i = 0; i < 7; ++i) loop.world().add_robot(sim::Team::Yellow, i, {0.0, -1.2 + 0.4 * i}, 3.14);
    place_ball(loop.world(), {0, 4});
    Contact c;
    loop.run(8.0, [](skills::FrameCommands& f, double now) {
      f.set_intent(intent(1, tiki_msg_INTENT_GO_TO, 3.0, 0.0, now));
    }, [&](const sim::World& w) {
      watch_contacts(w, c);
      return true;
    });
    const sim::Robot* r = loop.world().find(sim::Team::Blue, 1);
    EXPECT_LT(model::distance(r->pos, {3.0, 0.0}), 0.02) << "start y " << y0;
    EXPECT_EQ(c.contacts, 0) << "start y " << y0 << ", closest " << c.closest;
    for (int i = 0; i < 7; ++i) {
      EXPECT_LT(model::distance(loop.world().find(sim::Team::Yellow, i)->pos, {0.0, -1.2 + 0.4 * i}), 0.01);
    }
  }
}

TEST(PlannerSim, TwoOfOursSwappingPlacesDoNotCollide) {
  for (const double dy : {0.0, 0.1}) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 1, {-2.0, 0.0}, 0.0);
    loop.world().add_robot(sim::Team::Blue, 2, {2.0, dy}, 3.14);
    place_ball(loop.world(), {0, 4});
    Contact c;
    loop.run(6.0, [&](skills::FrameCommands& f, double now) {
      f.set_intent(intent(1, tiki_msg_INTENT_GO_TO, 2.0, dy, now));
      f.set_intent(intent(2, tiki_msg_INTENT_GO_TO, -2.0, 0.0, now));
    }, [&](const sim::World& w) {
      watch_contacts(w, c, true);
      return true;
    });
    EXPECT_EQ(c.contacts, 0) << "dy " << dy << ", closest " << c.closest;
    EXPECT_LT(model::distance(loop.world().find(sim::Team::Blue, 1)->pos, {2.0, dy}), 0.02);
    EXPECT_LT(model::distance(loop.world().find(sim::Team::Blue, 2)->pos, {-2.0, 0.0}), 0.02);
  }
}

TEST(PlannerSim, HeadOnOpponentIsNeverClosedOnFasterThanTheRules) {
  for (const double speed : {1.0, 1.4}) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 1, {-2.5, 0.0}, 0.0);
    loop.world().add_robot(sim::Team::Yellow, 1, {2.5, 0.0}, 3.14);
    place_ball(loop.world(), {0, 4});
    Contact c;
    loop.run(5.0, [&](skills::FrameCommands& f, double now) {
      f.set_intent(intent(1, tiki_msg_INTENT_GO_TO, 2.5, 0.0, now));
      sim::RobotCommand rc;  // theirs drives straight at ours, whatever ours does
      rc.frame = sim::RobotCommand::Frame::Global;
      rc.v1 = -speed;
      loop.world().command(*loop.world().find(sim::Team::Yellow, 1), rc);
    }, [&](const sim::World& w) {
      watch_contacts(w, c);
      return true;
    });
    EXPECT_LT(c.closing_at_contact, model::rules::kCrashSpeed) << "opponent at " << speed << " m/s";
    // Ours at fault would mean it closed faster than the opponent's own speed along the line.
    EXPECT_LE(c.closing_at_contact, speed + 0.3) << "opponent at " << speed << " m/s";
  }
}

TEST(PlannerSim, ReachesTheBallBesideAStandingOpponent) {
  // The kick's point behind the ball lies next to a standing opponent: approached slowly, reached.
  SimLoop loop;
  loop.world().add_robot(sim::Team::Blue, 1, {-2.0, 0.5}, 0.0);
  loop.world().add_robot(sim::Team::Yellow, 1, {0.0, -0.2}, 3.14);
  place_ball(loop.world(), {0.0, 0.0});
  Contact c;
  std::uint64_t kicks = 0;
  loop.run(6.0, [&](skills::FrameCommands& f, double now) {
    auto in = intent(1, tiki_msg_INTENT_KICK, 3.0, 0.0, now);
    in.kick_kind = tiki_msg_KICK_FLAT;
    in.kick_speed = 3.0;
    f.set_intent(in);
  }, [&](const sim::World& w) {
    watch_contacts(w, c);
    kicks = w.kicks();
    return kicks == 0;
  });
  EXPECT_GT(kicks, 0u) << "the ball was kicked";
  EXPECT_LT(c.closing_at_contact, model::rules::kCrashSpeed);
}

TEST(PlannerSim, AlongTheBoundaryPastStandingRobotsStaysOnTheFloor) {
  SimLoop loop;
  const model::Field f = loop.world().config().field;
  const double edge = f.half_width() - 0.15;
  loop.world().add_robot(sim::Team::Blue, 1, {-3.0, edge}, 0.0);
  loop.world().add_robot(sim::Team::Yellow, 1, {0.0, edge}, 0.0);
  loop.world().add_robot(sim::Team::Yellow, 2, {0.0, edge - 0.35}, 0.0);
  loop.world().add_robot(sim::Team::Yellow, 3, {1.0, edge + 0.25}, 0.0);
  place_ball(loop.world(), {0, -3});
  const double limit = f.half_width() + f.boundary - loop.settings.robot.radius;
  double outmost = 0;
  Contact c;
  loop.run(6.0, [&](skills::FrameCommands& fc, double now) {
    fc.set_intent(intent(1, tiki_msg_INTENT_GO_TO, 3.0, edge, now));
  }, [&](const sim::World& w) {
    outmost = std::max(outmost, w.find(sim::Team::Blue, 1)->pos.y);
    watch_contacts(w, c);
    return true;
  });
  EXPECT_LE(outmost, limit + 0.01);
  EXPECT_EQ(c.contacts, 0) << "closest " << c.closest;
  EXPECT_LT(model::distance(loop.world().find(sim::Team::Blue, 1)->pos, {3.0, edge}), 0.02);
}

TEST(PlannerSim, AnOpponentStandingOnTheTargetIsNotPushedAway) {
  // Sent where an opponent stands (a formation spot, a mark point): ours comes up to it and
  // stays there; driving on would push it back (the rules' pushing foul beyond 0.2 m).
  for (const Vec2 target : {Vec2{0.0, 0.0}, Vec2{0.12, 0.05}}) {
    SimLoop loop;
    loop.world().add_robot(sim::Team::Blue, 1, {-2.0, 0.3}, 0.0);
    loop.world().add_robot(sim::Team::Yellow, 1, {0.05, 0.0}, 3.14);
    place_ball(loop.world(), {0, 4});
    loop.run(5.0, [&](skills::FrameCommands& f, double now) {
      f.set_intent(intent(1, tiki_msg_INTENT_GO_TO, target.x, target.y, now));
    });
    const Vec2 theirs = loop.world().find(sim::Team::Yellow, 1)->pos;
    EXPECT_LT(model::distance(theirs, {0.05, 0.0}), 0.1) << "target " << target.x << ", " << target.y;
    EXPECT_LT(model::distance(loop.world().find(sim::Team::Blue, 1)->pos, target), 0.35) << "came up to it";
  }
}
