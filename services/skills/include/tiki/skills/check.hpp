// Bad intents (DESIGN.md §4): a non-finite number, an unknown robot or kind, a point off the
// field, a negative speed or radius is refused; a kick above the ball's limit or a dribbler out of
// 0..1 is clamped. Either is counted per kind (tiki::BadInput logs it, once a second per kind).
#pragma once

#include <string>

#include "tiki/common/bad_input.hpp"
#include "tiki/idl/topics.hpp"
#include "tiki/model/field.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

struct Checked {
  bool ok = true;    // false: refused, the robot stops
  std::string note;  // what was refused or clamped
};

// Checks `in`, clamping in place what may be clamped.
Checked check_intent(tiki_msg_RobotIntent& in, const model::Field& field, const Settings& s,
                     BadInput& bad);

}  // namespace tiki::skills
