// The one table of tiki's DDS topics: every topic's name, type and QoS (DESIGN.md §2).
// Nothing else in the project spells a topic name; services/common builds DDS QoS from this table.
#pragma once

#include <cstdint>
#include <tuple>

extern "C" {
#include "common.h"
#include "control.h"
#include "decision.h"
#include "game.h"
#include "pass.h"
#include "search.h"
#include "sim.h"
#include "system.h"
#include "vision.h"
#include "world.h"
}

namespace tiki::topics {

enum class Reliability : std::uint8_t { BestEffort, Reliable };
enum class Durability : std::uint8_t { Volatile, TransientLocal };
enum class Ownership : std::uint8_t { Shared, Exclusive };
enum class Liveliness : std::uint8_t { Automatic, ManualByTopic };

struct Qos {
  Reliability reliability;
  Durability durability;
  std::int32_t depth;       // keep last this many samples per instance
  double deadline_s;        // 0: no deadline
  Ownership ownership;
  Liveliness liveliness;
  double lease_s;           // liveliness lease of every writer
};

// Streams: the newest sample matters, a lost one is replaced by the next.
inline constexpr Qos stream(std::int32_t depth = 1, double deadline_s = 0.0) {
  return {Reliability::BestEffort, Durability::Volatile, depth, deadline_s, Ownership::Shared,
          Liveliness::Automatic, 1.0};
}
// State: every change arrives, and a process that starts late gets the last value at once.
inline constexpr Qos state() {
  return {Reliability::Reliable, Durability::TransientLocal, 1, 0.0, Ownership::Shared,
          Liveliness::Automatic, 1.0};
}

template <class T>
struct Topic {
  using type = T;
  const char* name;
  const dds_topic_descriptor_t* descriptor;
  Qos qos;
};

inline constexpr Topic<tiki_msg_VisionFrame> vision_frame{
    "vision/frame", &tiki_msg_VisionFrame_desc, stream(4)};  // keyed by camera
inline constexpr Topic<tiki_msg_FieldGeometry> vision_geometry{
    "vision/geometry", &tiki_msg_FieldGeometry_desc, state()};
inline constexpr Topic<tiki_msg_RefereeState> game_referee{
    "game/referee", &tiki_msg_RefereeState_desc, state()};
inline constexpr Topic<tiki_msg_WorldState> world_state{
    "world/state", &tiki_msg_WorldState_desc, stream()};
inline constexpr Topic<tiki_msg_PassMap> pass_map{
    "pass/map", &tiki_msg_PassMap_desc, stream()};  // keyed by shard
inline constexpr Topic<tiki_msg_ShotMap> shot_map{
    "shot/map", &tiki_msg_ShotMap_desc, stream()};  // keyed by shard
inline constexpr Topic<tiki_msg_RunMap> run_map{
    "run/map", &tiki_msg_RunMap_desc, stream()};    // keyed by shard
inline constexpr Topic<tiki_msg_DecisionDebug> decision_debug{
    "decision/debug", &tiki_msg_DecisionDebug_desc, stream()};
// Exclusive ownership: the strongest decider owns each robot's intent. Liveliness is asserted by
// writing (every world state, 60 Hz), so a decider that dies or stops writing for three frames
// loses its robots to the standby: the failover stays within 100 ms.
inline constexpr Topic<tiki_msg_RobotIntent> decision_intent{
    "decision/intent", &tiki_msg_RobotIntent_desc,
    {Reliability::Reliable, Durability::Volatile, 1, 0.0, Ownership::Exclusive,
     Liveliness::ManualByTopic, 0.05}};
// State per robot (keyed by robot): a decider that starts late gets every robot's skill at once,
// and a phase change (a kick left, a pass caught) is never lost.
inline constexpr Topic<tiki_msg_SkillState> skills_state{
    "skills/state", &tiki_msg_SkillState_desc, state()};
// A stale command is dangerous: the deadline makes a silent writer visible at once.
inline constexpr Topic<tiki_msg_RobotCommand> control_command{
    "control/command", &tiki_msg_RobotCommand_desc, stream(1, 0.1)};
inline constexpr Topic<tiki_msg_RobotFeedback> radio_feedback{
    "radio/feedback", &tiki_msg_RobotFeedback_desc, stream()};
inline constexpr Topic<tiki_msg_ServiceStatus> system_status{
    "system/status", &tiki_msg_ServiceStatus_desc, state()};
inline constexpr Topic<tiki_msg_ParameterUpdate> system_parameter{
    "system/parameter", &tiki_msg_ParameterUpdate_desc, state()};  // keyed by service and name

// The simulator's ground truth (test rig only: the game controller, tests, benchmarks).
inline constexpr Topic<tiki_msg_SimTruth> sim_truth{
    "sim/truth", &tiki_msg_SimTruth_desc, stream()};

// Every topic, for tools that handle them all (tiki-topic, the recorder, the viewer).
inline constexpr auto all = std::make_tuple(vision_frame, vision_geometry, game_referee, world_state,
                                            pass_map, shot_map, run_map, decision_intent,
                                            decision_debug, skills_state, control_command,
                                            radio_feedback, system_status, system_parameter,
                                            sim_truth);

}  // namespace tiki::topics
