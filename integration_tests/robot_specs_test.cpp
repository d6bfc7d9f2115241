// tiki-radio's robot specs (robot_specs.hpp) as tiki-sim's protocol takes them: the simulated
// robots become the physics file's, a robot with its own section its own, the other team's stay.
#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <vector>

#include "files.hpp"
#include "tiki/common/bad_input.hpp"
#include "tiki/radio/robot_specs.hpp"
#include "tiki/sim/protocol.hpp"

using namespace tiki;

TEST(RobotSpecs, TheRadiosSpecsBuildTheSimulatedRobots) {
  const auto file = test::write_temp_file(
      "ours:\n  center_to_dribbler: 0.07\n  kick_flat_max: 6\nours_3:\n  center_to_dribbler: 0.08\n");
  const Physics phys = load_physics(file);
  std::remove(file.c_str());
  sim::World world{sim::WorldConfig{}};  // 6 robots a team, the default spec
  BadInput bad{"test"};
  sim::Protocol protocol{world, bad};
  const auto bytes = radio::robot_specs_command(phys, radio::Team::Yellow);
  const auto reply = protocol.simulator_command(bytes);
  EXPECT_EQ(reply.errors_size(), 0);
  const std::string answer = reply.SerializeAsString();
  const auto errors = radio::robot_specs_reply(std::vector<std::uint8_t>(answer.begin(), answer.end()));
  ASSERT_TRUE(errors.has_value());
  EXPECT_TRUE(errors->empty());
  EXPECT_EQ(bad.total(), 0u);
  for (const sim::Robot& r : world.robots()) {
    if (r.team == sim::Team::Blue) {
      EXPECT_DOUBLE_EQ(r.spec.center_to_dribbler, model::RobotParams{}.center_to_dribbler) << r.id;
      continue;
    }
    EXPECT_FLOAT_EQ(static_cast<float>(r.spec.center_to_dribbler), r.id == 3 ? 0.08F : 0.07F) << r.id;
    EXPECT_FLOAT_EQ(static_cast<float>(r.spec.kick_flat_max), 6.0F) << r.id;
    EXPECT_FLOAT_EQ(static_cast<float>(r.spec.max_speed), static_cast<float>(phys.ours.max_speed)) << r.id;
  }
  // A robot that comes on later is built from its spec too (ids 0..15 are sent).
  ASSERT_TRUE(world.add_robot(sim::Team::Yellow, 10, {2, 2}, 0));
  EXPECT_FLOAT_EQ(static_cast<float>(world.find(sim::Team::Yellow, 10)->spec.center_to_dribbler), 0.07F);
}
