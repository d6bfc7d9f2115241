#include "tiki/common/physics.hpp"

#include <cmath>
#include <optional>
#include <string_view>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "tiki/common/config.hpp"

namespace tiki {

static_assert(tiki_msg_MAX_ROBOTS_PER_TEAM == model::kMaxRobotsPerTeam,
              "the DDS types (common.idl) and model/ must bound a team alike");

namespace {

// Every parameter of the file, declared once: name, where it lives, unit, meaning. The shipped
// file is physics_file_text() (a test checks they agree).
struct Field {
  const char* name;
  double* value;
  const char* unit;
  const char* meaning;
};
using Fields = std::vector<Field>;

Fields ball_fields(model::BallParams& b) {
  return {{"radius", &b.radius, "m", "ball radius"},
          {"acc_slide", &b.acc_slide, "m/s^2", "deceleration while sliding after a flat kick"},
          {"acc_roll", &b.acc_roll, "m/s^2", "deceleration while rolling"},
          {"k_switch", &b.k_switch, "-", "sliding turns into rolling at this fraction of the kick speed"},
          {"max_speed", &b.max_speed, "m/s", "the rule's ball speed limit: no kick is asked or sent faster"},
          {"gravity", &b.gravity, "m/s^2", "gravity, for chips"},
          {"chip_damping_xy_first", &b.chip_damping_xy_first, "-", "horizontal speed kept at a chip's first landing"},
          {"chip_damping_xy_others", &b.chip_damping_xy_others, "-", "horizontal speed kept at each later landing"},
          {"chip_damping_z", &b.chip_damping_z, "-", "vertical speed kept at each landing"},
          {"chip_min_hop_height", &b.chip_min_hop_height, "m", "a hop lower than this counts as rolling"}};
}

Fields robot_fields(model::RobotParams& r) {
  return {{"radius", &r.radius, "m", "robot radius"},
          {"height", &r.height, "m", "robot height (a chip above it passes)"},
          {"max_speed", &r.max_speed, "m/s", "top speed"},
          {"max_accel", &r.max_accel, "m/s^2", "acceleration"},
          {"max_brake", &r.max_brake, "m/s^2", "braking deceleration"},
          {"reaction_time", &r.reaction_time, "s", "delay before a robot reacts"},
          {"dribbler_reach", &r.dribbler_reach, "m", "extra reach when receiving with the dribbler"},
          {"chip_elevation", &r.chip_elevation, "rad", "elevation of a chip kick above the ground"},
          {"max_angular_accel", &r.max_angular_accel, "rad/s^2", "turning acceleration"},
          {"center_to_dribbler", &r.center_to_dribbler, "m",
           "centre to the dribbler bar, where the ball touches it and the kicker fires (may lie inside the hull's front)"},
          {"dribbler_width", &r.dribbler_width, "m", "width of the dribbler bar, where the ball is held and kicked"},
          {"kick_flat_max", &r.kick_flat_max, "m/s", "the flat kicker's top ball speed (from a standing robot)"},
          {"kick_chip_max", &r.kick_chip_max, "m/s", "the chip kicker's top ball speed (from a standing robot)"}};
}

void read_section(const YAML::Node& node, const std::string& section, Fields fields,
                  const std::string& path) {
  if (!node) return;
  if (!node.IsMap()) throw ConfigError(path + ": " + section + " must be a map");
  for (const auto& kv : node) {
    const auto key = kv.first.as<std::string>();
    double* target = nullptr;
    for (auto& f : fields) {
      if (key == f.name) target = f.value;
    }
    if (target == nullptr) throw ConfigError(path + ": unknown parameter " + section + "." + key);
    double v = 0;
    try {
      v = kv.second.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(path + ": " + section + "." + key + " must be a number");
    }
    if (!std::isfinite(v) || v < 0) {
      throw ConfigError(path + ": " + section + "." + key + " must be a number >= 0");
    }
    *target = v;
  }
}

}  // namespace

std::string default_physics_path() { return TIKI_DEPLOY_DIR "/config/physics.yaml"; }

Config::Param<std::string>& add_physics_param(Config& cfg, const std::string& use) {
  return cfg.add("physics", default_physics_path(), "path",
                 "the shared physics parameters (ball, robot classes)" + (use.empty() ? "" : ": " + use));
}

namespace {

// "ours_<id>": the section of one of our robots that differs from the class.
std::optional<int> robot_section_id(const std::string& s) {
  constexpr std::string_view prefix = "ours_";
  if (s.size() <= prefix.size() || s.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  int id = 0;
  for (std::size_t i = prefix.size(); i < s.size(); ++i) {
    if (s[i] < '0' || s[i] > '9' || id > model::kMaxRobotsPerTeam) return std::nullopt;
    id = id * 10 + (s[i] - '0');
  }
  if (id >= model::kMaxRobotsPerTeam) return std::nullopt;
  return id;
}

void check_robot(const model::RobotParams& r, const std::string& what, const std::string& path) {
  for (double v : {r.radius, r.max_speed, r.max_accel, r.max_brake, r.max_angular_accel,
                   r.center_to_dribbler, r.dribbler_width, r.kick_flat_max, r.kick_chip_max}) {
    if (!(v > 0)) {
      throw ConfigError(path + ": " + what + ": radius, speeds, accelerations, the dribbler and the kicker's limits must be > 0");
    }
  }
  if (!(r.center_to_dribbler <= r.radius)) {
    throw ConfigError(path + ": " + what + ".center_to_dribbler must lie within the body (<= radius)");
  }
  const double room = model::widest_dribbler(r);
  if (!(r.dribbler_width <= room)) {
    throw ConfigError(path + ": " + what + fmt::format(".dribbler_width must fit the body: at most {:.4f} m "
                                                       "at center_to_dribbler {} m", room, r.center_to_dribbler));
  }
}

}  // namespace

const model::RobotParams& Physics::our_robot(int id) const {
  const auto it = ours_by_id.find(id);
  return it == ours_by_id.end() ? ours : it->second;
}

Physics load_physics(const std::string& path) {
  Physics p;
  YAML::Node root;
  try {
    root = YAML::LoadFile(path);
  } catch (const YAML::Exception& e) {
    throw ConfigError(path + ": " + e.what());
  }
  if (root && !root.IsNull()) {
    if (!root.IsMap()) throw ConfigError(path + ": expected sections ball, ours, theirs (and ours_<id>)");
    for (const auto& kv : root) {
      const auto s = kv.first.as<std::string>();
      if (s != "ball" && s != "ours" && s != "theirs" && !robot_section_id(s)) {
        throw ConfigError(path + ": unknown section '" + s + "' (ball, ours, theirs, ours_<id> for id 0.." +
                          std::to_string(model::kMaxRobotsPerTeam - 1) + ")");
      }
    }
    read_section(root["ball"], "ball", ball_fields(p.ball), path);
    read_section(root["ours"], "ours", robot_fields(p.ours), path);
    read_section(root["theirs"], "theirs", robot_fields(p.theirs), path);
    // A robot of ours built differently: the class, with the section's values over it.
    for (const auto& kv : root) {
      const auto s = kv.first.as<std::string>();
      const auto id = robot_section_id(s);
      if (!id) continue;
      model::RobotParams r = p.ours;
      read_section(kv.second, s, robot_fields(r), path);
      p.ours_by_id[*id] = r;
    }
  }
  if (!(p.ball.k_switch > 0 && p.ball.k_switch <= 1)) throw ConfigError(path + ": ball.k_switch must be in (0, 1]");
  for (double v : {p.ball.acc_slide, p.ball.acc_roll, p.ball.gravity}) {
    if (!(v > 0)) throw ConfigError(path + ": the ball's decelerations and gravity must be > 0");
  }
  check_robot(p.ours, "ours", path);
  check_robot(p.theirs, "theirs", path);
  for (const auto& [id, r] : p.ours_by_id) check_robot(r, "ours_" + std::to_string(id), path);
  return p;
}

std::string physics_file_text() {
  Physics p;
  std::string out =
      "# The physics every predicting and driving process shares (world model, pass search, decision,\n"
      "# skills, radio, sim): one ball and two robot classes, ours (what our robots do) and theirs (what\n"
      "# opponents are assumed to do). The vision's ball models (SSL_GeometryModels), when sent,\n"
      "# replace the ball's decelerations, k_switch and chip dampings. Made from the declarations in\n"
      "# services/common/src/physics.cpp (a test checks they agree). Each line: value  # unit: meaning.\n";
  const std::pair<const char*, Fields> sections[] = {
      {"ball", ball_fields(p.ball)}, {"ours", robot_fields(p.ours)}, {"theirs", robot_fields(p.theirs)}};
  for (const auto& [name, fields] : sections) {
    out += std::string(name) + ":\n";
    for (const auto& f : fields) {
      out += fmt::format("  {}: {}  # {}: {}\n", f.name, *f.value, f.unit, f.meaning);
    }
  }
  out +=
      "# A robot of ours built differently (a real robot whose dribbler sits elsewhere) gets a section\n"
      "# ours_<id> (id 0..15) holding only what differs from ours, for example:\n"
      "# ours_3:\n"
      "#   center_to_dribbler: 0.07\n";
  return out;
}

void apply_ball_models(model::BallParams& ball, const tiki_msg_BallModels& m) {
  if (m.has_straight_two_phase && std::isfinite(m.acc_slide) && std::isfinite(m.acc_roll) &&
      m.acc_slide != 0 && m.acc_roll != 0 && m.k_switch > 0 && m.k_switch <= 1) {
    ball.acc_slide = std::abs(m.acc_slide);
    ball.acc_roll = std::abs(m.acc_roll);
    ball.k_switch = m.k_switch;
  }
  if (m.has_chip_fixed_loss && m.damping_xy_first_hop > 0 && m.damping_xy_first_hop <= 1 &&
      m.damping_xy_other_hops > 0 && m.damping_xy_other_hops <= 1 && m.damping_z >= 0 &&
      m.damping_z < 1) {
    ball.chip_damping_xy_first = m.damping_xy_first_hop;
    ball.chip_damping_xy_others = m.damping_xy_other_hops;
    ball.chip_damping_z = m.damping_z;
  }
}

model::Field field_from(const tiki_msg_FieldGeometry& g) {
  model::Field f = g.field_length >= 10.5 ? model::Field::division_a() : model::Field::division_b();
  if (g.field_length > 0) f.length = g.field_length;
  if (g.field_width > 0) f.width = g.field_width;
  if (g.goal_width > 0) f.goal_width = g.goal_width;
  if (g.goal_depth > 0) f.goal_depth = g.goal_depth;
  if (g.penalty_area_depth > 0) f.defense_depth = g.penalty_area_depth;
  if (g.penalty_area_width > 0) f.defense_width = g.penalty_area_width;
  if (g.boundary_width > 0) f.boundary = g.boundary_width;
  return f;
}

}  // namespace tiki
