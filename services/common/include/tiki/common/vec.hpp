// Between the DDS types' plain vectors and model/'s vector maths.
#pragma once

#include "tiki/idl/topics.hpp"
#include "tiki/model/vec2.hpp"

namespace tiki {

inline model::Vec2 vec(tiki_msg_Vec2 v) { return {v.x, v.y}; }
inline tiki_msg_Vec2 msg(model::Vec2 v) { return {v.x, v.y}; }

}  // namespace tiki
