// The numbers the league's rules set, in one home: whoever enforces them (the rig's game
// controller) and whoever keeps them (the decider, the skills) reads them here.
#pragma once

namespace tiki::model::rules {

inline constexpr double kMaxBallSpeed = 6.5;      // m/s, no kick may be faster
inline constexpr double kStopMaxRobotSpeed = 1.5;  // m/s, every robot during STOP
inline constexpr double kStopBallDistance = 0.5;   // m, every robot from the ball during STOP
inline constexpr double kDefenseAreaMargin = 0.2;  // m, kept from the opponent's defense area

}  // namespace tiki::model::rules
