// The last line against the rules' crash foul (closing faster than kCrashSpeed along the line
// between two centres at contact), applied to a velocity after planning: towards each robot
// nearby the closing speed is held to what can still be braked, over the gap left after our
// reaction time, to the crash speed less a margin at contact. Contact itself stays allowed (a
// ball beside a standing opponent is reached), only slowly; once touching, nothing more towards
// the other robot (driving on pushes it back: the rules' pushing foul), along it freely.
#pragma once

#include <cstdint>

#include "tiki/model/vec2.hpp"
#include "tiki/skills/obstacles.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

// `v` (ours `id` at `p`) limited against every other robot in `obs`, within `vmax`.
model::Vec2 crash_limit(std::uint8_t id, model::Vec2 p, model::Vec2 v, double vmax, const Obstacles& obs,
                        const Settings& s);

}  // namespace tiki::skills
