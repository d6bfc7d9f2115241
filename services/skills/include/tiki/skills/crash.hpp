// The last line against the rules' crash foul (closing faster than kCrashSpeed along the line
// between two centres at contact), applied to a velocity after planning: towards each robot
// nearby the closing speed is held to what can still be braked, over the gap left after our
// reaction time, to standing at contact; on the ball (`touch`: a ball beside a standing opponent
// is reached) to the crash speed less a margin, contact allowed; once touching, nothing more towards
// the other robot (driving on pushes it back: the rules' pushing foul), along it freely. Only our
// own approach is taken back, down to standing: a robot coming at ours is not fled from (the
// faster one is at fault, and shying aside would cost a catch or a block).
#pragma once

#include <cstdint>

#include "tiki/model/vec2.hpp"
#include "tiki/skills/obstacles.hpp"
#include "tiki/skills/settings.hpp"

namespace tiki::skills {

// `v` (ours `id` at `p`) limited against every other robot in `obs`, within `vmax`.
model::Vec2 crash_limit(std::uint8_t id, model::Vec2 p, model::Vec2 v, double vmax, bool touch,
                        const Obstacles& obs, const Settings& s);

}  // namespace tiki::skills
