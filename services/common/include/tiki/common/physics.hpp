// The physics parameters every predicting process shares: one ball and two robot classes (ours,
// theirs; each a robot spec: body, drive, dribbler and kicker), robots of ours that differ, from one file (deploy/config/physics.yaml); the vision's ball models override the
// ball's when they are sent. Also the field from the vision geometry.
#pragma once

#include <map>
#include <string>

#include "tiki/common/config.hpp"
#include "tiki/idl/topics.hpp"
#include "tiki/model/ball.hpp"
#include "tiki/model/field.hpp"
#include "tiki/model/robot.hpp"

namespace tiki {

struct Physics {
  model::BallParams ball;
  model::RobotParams ours;
  model::RobotParams theirs;
  // Robots of ours built differently from the class (the file's ours_<id> sections), by id.
  std::map<int, model::RobotParams> ours_by_id;
  // Robot `id` of ours: its own section's spec, else the class's.
  const model::RobotParams& our_robot(int id) const;
};

std::string default_physics_path();
// The `physics` parameter (the file's path) of every process that predicts or drives; `use`, when
// given, says in --help what this process takes from the file.
Config::Param<std::string>& add_physics_param(Config& cfg, const std::string& use = "");

// Strict: unknown sections or keys, values that are not positive numbers: ConfigError naming them.
Physics load_physics(const std::string& path = default_physics_path());

// The shipped physics file (deploy/config/physics.yaml): every parameter's default, unit, meaning.
std::string physics_file_text();

// The ball models the vision sends (SSL_GeometryModels) replace the configured values.
void apply_ball_models(model::BallParams& ball, const tiki_msg_BallModels& models);

// Our frame's field from the vision geometry (already in metres; the vision filled in the defense
// area when the sender left it out).
model::Field field_from(const tiki_msg_FieldGeometry& g);

}  // namespace tiki
