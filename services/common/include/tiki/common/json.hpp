// Every DDS type of the topic table as JSON (tiki-topic, the recorder, the viewer).
#pragma once

#include <nlohmann/json.hpp>

#include "tiki/idl/topics.hpp"

namespace tiki {

nlohmann::json to_json(const tiki_msg_VisionFrame& m);
nlohmann::json to_json(const tiki_msg_FieldGeometry& m);
nlohmann::json to_json(const tiki_msg_RefereeState& m);
nlohmann::json to_json(const tiki_msg_WorldState& m);
nlohmann::json to_json(const tiki_msg_PassMap& m);
nlohmann::json to_json(const tiki_msg_ShotMap& m);
nlohmann::json to_json(const tiki_msg_RunMap& m);
nlohmann::json to_json(const tiki_msg_DecisionDebug& m);
nlohmann::json to_json(const tiki_msg_RobotIntent& m);
nlohmann::json to_json(const tiki_msg_SkillState& m);
nlohmann::json to_json(const tiki_msg_RobotCommand& m);
nlohmann::json to_json(const tiki_msg_RobotFeedback& m);
nlohmann::json to_json(const tiki_msg_ServiceStatus& m);
nlohmann::json to_json(const tiki_msg_ParameterUpdate& m);
nlohmann::json to_json(const tiki_msg_SimTruth& m);

// Names of enum values, as the JSON shows them.
const char* name_of(tiki_msg_TeamColor v);
const char* name_of(tiki_msg_GameCommand v);
const char* name_of(tiki_msg_GameStage v);
const char* name_of(tiki_msg_KickKind v);
const char* name_of(tiki_msg_IntentKind v);
const char* name_of(tiki_msg_MarkMode v);
const char* name_of(tiki_msg_Role v);
const char* name_of(tiki_msg_AttackChoice v);
const char* name_of(tiki_msg_SkillPhase v);
const char* name_of(tiki_msg_ServiceState v);

}  // namespace tiki
