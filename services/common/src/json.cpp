#include "tiki/common/json.hpp"

#include "tiki/common/seq.hpp"
#include "tiki/common/utf8.hpp"

namespace tiki {

using nlohmann::json;

namespace {

// A bounded string as valid UTF-8: a sample from any writer prints (json::dump refuses bad bytes).
template <std::size_t N>
std::string text(const char (&s)[N]) {
  return valid_utf8(str(s));
}

json vec(const tiki_msg_Vec2& v) { return json::array({v.x, v.y}); }

template <class Seq, class Fn>
json list(const Seq& s, Fn fn) {
  json a = json::array();
  for (const auto& e : view(s)) a.push_back(fn(e));
  return a;
}

template <std::size_t N>
const char* pick(const char* const (&names)[N], int v) {
  return v >= 0 && static_cast<std::size_t>(v) < N ? names[v] : "?";
}

json vision_robot(const tiki_msg_VisionRobot& r) {
  return {{"id", r.id},           {"confidence", r.confidence}, {"pos", vec(r.pos)},
          {"orientation", r.orientation}, {"has_orientation", r.has_orientation},
          {"height", r.height}};
}

json team_info(const tiki_msg_TeamInfo& t) {
  return {{"name", text(t.name)},
          {"score", t.score},
          {"red_cards", t.red_cards},
          {"yellow_cards", t.yellow_cards},
          {"yellow_card_times_left", list(t.yellow_card_times_left, [](double d) { return d; })},
          {"timeouts_left", t.timeouts_left},
          {"timeout_time_left", t.timeout_time_left},
          {"goalie", t.goalie},
          {"max_allowed_bots", t.max_allowed_bots},
          {"foul_counter", t.foul_counter},
          {"can_place_ball", t.can_place_ball}};
}

json robot_state(const tiki_msg_RobotState& r) {
  return {{"id", r.id},
          {"pos", vec(r.pos)},
          {"orientation", r.orientation},
          {"vel", vec(r.vel)},
          {"angular_vel", r.angular_vel},
          {"visible", r.visible},
          {"confidence", r.confidence},
          {"has_ball", r.has_ball}};
}

json pass(const tiki_msg_PassCandidate& p) {
  return {{"kind", name_of(p.kind)},
          {"direction", p.direction},
          {"kick_speed", p.kick_speed},
          {"receiver_id", p.receiver_id},
          {"receive_point", vec(p.receive_point)},
          {"receive_time", p.receive_time},
          {"opponent_time", p.opponent_time},
          {"margin", p.margin},
          {"score", p.score}};
}

json rect(const tiki_msg_Rect& r) { return {{"min", vec(r.min)}, {"max", vec(r.max)}}; }

json run_zone(const tiki_msg_RunZone& z) {
  return {{"index", z.index},         {"area", rect(z.area)}, {"nx", z.nx},
          {"ny", z.ny},               {"step", z.step},       {"best", vec(z.best)},
          {"best_score", z.best_score}, {"scores", list(z.scores, [](float f) { return f; })}};
}

json role(const tiki_msg_RoleAssignment& r) {
  return {{"robot_id", r.robot_id}, {"role", name_of(r.role)}, {"zone", r.zone}, {"target", vec(r.target)}};
}

}  // namespace

const char* name_of(tiki_msg_TeamColor v) {
  static const char* const n[] = {"unknown", "blue", "yellow"};
  return pick(n, v);
}
const char* name_of(tiki_msg_GameCommand v) {
  static const char* const n[] = {
      "HALT", "STOP", "NORMAL_START", "FORCE_START", "OUR_KICKOFF_PREPARE",
      "THEIR_KICKOFF_PREPARE", "OUR_PENALTY_PREPARE", "THEIR_PENALTY_PREPARE", "OUR_DIRECT_FREE",
      "THEIR_DIRECT_FREE", "OUR_INDIRECT_FREE", "THEIR_INDIRECT_FREE", "OUR_TIMEOUT",
      "THEIR_TIMEOUT", "OUR_BALL_PLACEMENT", "THEIR_BALL_PLACEMENT", "OUR_GOAL", "THEIR_GOAL",
      "UNKNOWN"};
  return pick(n, v);
}
const char* name_of(tiki_msg_GameStage v) {
  static const char* const n[] = {
      "NORMAL_FIRST_HALF_PRE", "NORMAL_FIRST_HALF", "NORMAL_HALF_TIME", "NORMAL_SECOND_HALF_PRE",
      "NORMAL_SECOND_HALF", "EXTRA_TIME_BREAK", "EXTRA_FIRST_HALF_PRE", "EXTRA_FIRST_HALF",
      "EXTRA_HALF_TIME", "EXTRA_SECOND_HALF_PRE", "EXTRA_SECOND_HALF", "PENALTY_SHOOTOUT_BREAK",
      "PENALTY_SHOOTOUT", "POST_GAME", "UNKNOWN"};
  return pick(n, v);
}
const char* name_of(tiki_msg_KickKind v) {
  static const char* const n[] = {"none", "flat", "chip"};
  return pick(n, v);
}
const char* name_of(tiki_msg_IntentKind v) {
  static const char* const n[] = {"stop",       "go_to",      "kick",      "receive",
                                  "intercept",  "dribble_to", "place_ball", "keep_goal",
                                  "mark",       "defend",     "drag"};
  return pick(n, v);
}
const char* name_of(tiki_msg_MarkMode v) {
  static const char* const n[] = {"pass", "shot"};
  return pick(n, v);
}
const char* name_of(tiki_msg_Role v) {
  static const char* const n[] = {"none",     "keeper",  "attacker", "receiver",
                                  "runner",   "defender", "marker",  "off"};
  return pick(n, v);
}
const char* name_of(tiki_msg_AttackChoice v) {
  static const char* const n[] = {"none", "shoot", "pass", "keep"};
  return pick(n, v);
}
const char* name_of(tiki_msg_SkillPhase v) {
  static const char* const n[] = {"stopped",   "going",    "aligning",  "kicking",
                                  "kicked",    "receiving", "received", "dribbling",
                                  "done",      "refused"};
  return pick(n, v);
}
const char* name_of(tiki_msg_ServiceState v) {
  static const char* const n[] = {"starting", "running", "degraded", "stopping"};
  return pick(n, v);
}

json to_json(const tiki_msg_VisionFrame& m) {
  return {{"camera_id", m.camera_id},
          {"frame_number", m.frame_number},
          {"t_capture", m.t_capture},
          {"t_sent", m.t_sent},
          {"t_received", m.t_received},
          {"source", text(m.source)},
          {"balls", list(m.balls, [](const tiki_msg_VisionBall& b) -> json {
             return {{"confidence", b.confidence}, {"pos", vec(b.pos)}, {"z", b.z},
                     {"pixel", json::array({b.pixel_x, b.pixel_y})}};
           })},
          {"robots_blue", list(m.robots_blue, vision_robot)},
          {"robots_yellow", list(m.robots_yellow, vision_robot)}};
}

json to_json(const tiki_msg_FieldGeometry& m) {
  const auto& bm = m.ball_models;
  return {{"field_length", m.field_length},
          {"field_width", m.field_width},
          {"goal_width", m.goal_width},
          {"goal_depth", m.goal_depth},
          {"boundary_width", m.boundary_width},
          {"penalty_area_depth", m.penalty_area_depth},
          {"penalty_area_width", m.penalty_area_width},
          {"penalty_area_sent", m.penalty_area_sent},
          {"center_circle_radius", m.center_circle_radius},
          {"line_thickness", m.line_thickness},
          {"goal_center_to_penalty_mark", m.goal_center_to_penalty_mark},
          {"goal_height", m.goal_height},
          {"ball_radius", m.ball_radius},
          {"max_robot_radius", m.max_robot_radius},
          {"lines", list(m.lines, [](const tiki_msg_FieldLine& l) -> json {
             return {{"name", text(l.name)}, {"p1", vec(l.p1)}, {"p2", vec(l.p2)},
                     {"thickness", l.thickness}};
           })},
          {"arcs", list(m.arcs, [](const tiki_msg_FieldArc& a) -> json {
             return {{"name", text(a.name)}, {"center", vec(a.center)}, {"radius", a.radius},
                     {"a1", a.a1}, {"a2", a.a2}, {"thickness", a.thickness}};
           })},
          {"cameras", list(m.cameras, [](const tiki_msg_CameraCalibration& c) -> json {
             json j = {{"camera_id", c.camera_id}, {"focal_length", c.focal_length},
                       {"principal_point", json::array({c.principal_point_x, c.principal_point_y})},
                       {"distortion", c.distortion},
                       {"q", json::array({c.q0, c.q1, c.q2, c.q3})},
                       {"t", json::array({c.tx, c.ty, c.tz})},
                       {"pixel_size", json::array({c.pixel_width, c.pixel_height})}};
             if (c.has_derived_position) {
               j["derived_position"] = json::array({c.derived_x, c.derived_y, c.derived_z});
             }
             return j;
           })},
          {"ball_models",
           {{"straight_two_phase",
             bm.has_straight_two_phase
                 ? json{{"acc_slide", bm.acc_slide}, {"acc_roll", bm.acc_roll},
                        {"k_switch", bm.k_switch}}
                 : json(nullptr)},
            {"chip_fixed_loss",
             bm.has_chip_fixed_loss
                 ? json{{"damping_xy_first_hop", bm.damping_xy_first_hop},
                        {"damping_xy_other_hops", bm.damping_xy_other_hops},
                        {"damping_z", bm.damping_z}}
                 : json(nullptr)}}},
          {"t_received", m.t_received}};
}

json to_json(const tiki_msg_RefereeState& m) {
  json j = {{"our_color", name_of(m.our_color)},
            {"command", name_of(m.command)},
            {"next_command", name_of(m.next_command)},
            {"command_counter", m.command_counter},
            {"t_command", m.t_command},
            {"t_packet", m.t_packet},
            {"t_received", m.t_received},
            {"stage", name_of(m.stage)},
            {"stage_time_left", m.stage_time_left},
            {"current_action_time_remaining", m.current_action_time_remaining},
            {"ours", team_info(m.ours)},
            {"theirs", team_info(m.theirs)},
            {"we_defend_positive_x", m.we_defend_positive_x},
            {"designated_position",
             m.has_designated_position ? vec(m.designated_position) : json(nullptr)},
            {"game_events", list(m.game_events, [](const tiki_msg_GameEventInfo& e) -> json {
               return {{"type", e.type}, {"by_team", name_of(e.by_team)}, {"text", text(e.text)}};
             })},
            {"source", text(m.source)}};
  return j;
}

json to_json(const tiki_msg_WorldState& m) {
  const auto& b = m.ball;
  return {{"frame_id", m.frame_id},
          {"t_capture", m.t_capture},
          {"t_state", m.t_state},
          {"our_color", name_of(m.our_color)},
          {"flipped", m.flipped},
          {"ball",
           {{"pos", vec(b.pos)}, {"vel", vec(b.vel)}, {"z", b.z}, {"vz", b.vz},
            {"visible", b.visible}, {"confidence", b.confidence},
            {"last_touched_by", b.last_touched_by}}},
          {"ours", list(m.ours, robot_state)},
          {"theirs", list(m.theirs, robot_state)},
          {"latency",
           {{"vision", m.latency.vision}, {"loop", m.latency.loop}, {"stamp_error", m.latency.stamp_error},
            {"starts", m.latency.starts}}}};
}

namespace {

// What every search shard's answer carries (pass/map, shot/map, run/map).
template <class Map>
json shard_header(const Map& m) {
  return {{"shard", m.shard},
          {"shard_count", m.shard_count},
          {"frame_id", m.frame_id},
          {"t_state", m.t_state},
          {"t_capture", m.t_capture},
          {"compute_time", m.compute_time},
          {"backend", text(m.backend)}};
}

}  // namespace

json to_json(const tiki_msg_PassMap& m) {
  json j = shard_header(m);
  j["kick_origin"] = vec(m.kick_origin);
  j["best_flat"] = m.has_best_flat ? pass(m.best_flat) : json(nullptr);
  j["best_chip"] = m.has_best_chip ? pass(m.best_chip) : json(nullptr);
  j["feasible"] = list(m.feasible, pass);
  return j;
}

json to_json(const tiki_msg_ShotMap& m) {
  json j = shard_header(m);
  j["origin"] = vec(m.origin);
  j["kick_speed"] = m.kick_speed;
  j["rays"] = m.rays;
  j["ray_first"] = m.ray_first;
  j["ray_margin"] = list(m.ray_margin, [](double d) { return d; });
  return j;
}

json to_json(const tiki_msg_RunMap& m) {
  json j = shard_header(m);
  j["ball"] = vec(m.ball);
  j["zones"] = list(m.zones, run_zone);
  return j;
}

json to_json(const tiki_msg_DecisionDebug& m) {
  return {{"decider", text(m.decider)},
          {"frame_id", m.frame_id},
          {"t_capture", m.t_capture},
          {"t_decided", m.t_decided},
          {"phase", text(m.phase)},
          {"roles", list(m.roles, role)},
          {"choice", name_of(m.choice)},
          {"reason", text(m.reason)},
          {"shot", m.has_shot ? json{{"target", vec(m.shot_target)},
                                     {"open_angle", m.shot_open_angle},
                                     {"margin", m.shot_margin}}
                              : json(nullptr)},
          {"pass", m.has_pass ? pass(m.pass) : json(nullptr)},
          {"pass_held_frames", m.pass_held_frames},
          {"kick_wait", m.kick_wait},
          {"zones", list(m.zones, rect)},
          {"zone_best", list(m.zone_best, vec)},
          {"pass_map_fresh", m.pass_map_fresh},
          {"pass_shards", m.pass_shards},
          {"pass_shard_count", m.pass_shard_count},
          {"shot_map_fresh", m.shot_map_fresh},
          {"run_map_fresh", m.run_map_fresh},
          {"degraded", m.degraded}};
}

json to_json(const tiki_msg_RobotIntent& m) {
  return {{"robot_id", m.robot_id},
          {"kind", name_of(m.kind)},
          {"target", vec(m.target)},
          {"target_orientation", m.target_orientation},
          {"face_target", m.face_target},
          {"max_speed", m.max_speed},
          {"kick_kind", name_of(m.kick_kind)},
          {"kick_speed", m.kick_speed},
          {"dribbler", m.dribbler},
          {"avoid_ball", m.avoid_ball},
          {"keep_off_radius", m.keep_off_radius},
          {"kick_not_before", m.kick_not_before},
          {"ball_arrival_time", m.ball_arrival_time},
          {"redirect_target", m.has_redirect ? vec(m.redirect_target) : json(nullptr)},
          {"opponent_id", m.opponent_id},
          {"mark_mode", name_of(m.mark_mode)},
          {"frame_id", m.frame_id},
          {"t_capture", m.t_capture},
          {"t_issued", m.t_issued},
          {"decider", text(m.decider)}};
}

json to_json(const tiki_msg_SkillState& m) {
  return {{"robot_id", m.robot_id},
          {"kind", name_of(m.kind)},
          {"phase", name_of(m.phase)},
          {"simplified", m.simplified},
          {"note", text(m.note)},
          {"decider", text(m.decider)},
          {"intent_frame_id", m.intent_frame_id},
          {"frame_id", m.frame_id},
          {"t_capture", m.t_capture},
          {"t_phase", m.t_phase},
          {"t", m.t},
          {"way", m.moving ? vec(m.way) : json(nullptr)},
          {"goal", m.moving ? vec(m.goal) : json(nullptr)}};
}

json to_json(const tiki_msg_RobotCommand& m) {
  return {{"robot_id", m.robot_id},
          {"vel_forward", m.vel_forward},
          {"vel_left", m.vel_left},
          {"vel_angular", m.vel_angular},
          {"kick_kind", name_of(m.kick_kind)},
          {"kick_speed", m.kick_speed},
          {"dribbler", m.dribbler},
          {"frame_id", m.frame_id},
          {"t_capture", m.t_capture},
          {"set_size", m.set_size},
          {"t_issued", m.t_issued}};
}

json to_json(const tiki_msg_RobotFeedback& m) {
  return {{"robot_id", m.robot_id},         {"ball_in_dribbler", m.ball_in_dribbler},
          {"battery", m.battery},           {"capacitor", m.capacitor},
          {"kick_done", m.kick_done},       {"packets_lost", m.packets_lost},
          {"t_received", m.t_received}};
}

json to_json(const tiki_msg_ServiceStatus& m) {
  return {{"name", text(m.name)},       {"instance", text(m.instance)},
          {"state", name_of(m.state)}, {"pid", m.pid},
          {"host", text(m.host)},       {"t", m.t},
          {"uptime", m.uptime},        {"loop_period", m.loop_period},
          {"latency", m.latency},      {"cycles", m.cycles},
          {"errors", m.errors},        {"message", text(m.message)}};
}

json to_json(const tiki_msg_ParameterUpdate& m) {
  return {{"service", text(m.service)}, {"name", text(m.name)}, {"value", text(m.value)},
          {"t", m.t},                  {"sender", text(m.sender)}};
}

json to_json(const tiki_msg_SimTruth& m) {
  return {{"step", m.step},
          {"t_sim", m.t_sim},
          {"t", m.t},
          {"ball",
           {{"pos", vec(m.ball.pos)}, {"z", m.ball.z}, {"vel", vec(m.ball.vel)}, {"vz", m.ball.vz}}},
          {"robots", list(m.robots, [](const tiki_msg_TruthRobot& r) -> json {
             return {{"team", name_of(r.team)},
                     {"id", r.id},
                     {"pos", vec(r.pos)},
                     {"orientation", r.orientation},
                     {"vel", vec(r.vel)},
                     {"angular_vel", r.angular_vel},
                     {"ball_contact", r.ball_contact},
                     {"commanded_stop", r.commanded_stop}};
           })},
          {"kicks", m.kicks},
          {"last_kick_team", name_of(m.last_kick_team)},
          {"last_kick_id", m.last_kick_id},
          {"last_kick_speed", m.last_kick_speed},
          {"last_touch_team", name_of(m.last_touch_team)},
          {"last_touch_id", m.last_touch_id}};
}

}  // namespace tiki
