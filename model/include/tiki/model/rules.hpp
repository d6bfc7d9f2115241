// The numbers the league's rules set, in one home: whoever enforces them (the rig's game
// controller) and whoever keeps them (the decider, the skills) reads them here. Times are the
// game controller's defaults for Division A where the rules leave them to it.
#pragma once

namespace tiki::model::rules {

inline constexpr double kMaxBallSpeed = 6.5;      // m/s, no kick may be faster
inline constexpr double kStopMaxRobotSpeed = 1.5;  // m/s, every robot during STOP
inline constexpr double kStopBallDistance = 0.5;   // m, every robot from the ball during STOP
inline constexpr double kDefenseAreaMargin = 0.2;  // m, kept from the opponent's defense area
inline constexpr double kGraceS = 2.0;             // s to slow down, keep away, clear a line

// Bringing the ball into play.
inline constexpr double kInPlayDistance = 0.05;    // m the ball moves after a kick: in play
inline constexpr double kFreeKickTimeS = 5.0;      // s to take a free kick or kickoff (Division A)
inline constexpr double kPrepareTimeoutS = 10.0;   // s of PREPARE_* before the game goes on anyway
inline constexpr double kNoProgressS = 5.0;        // s the ball may rest in running play (Division A)
inline constexpr double kLineDistance = 0.2;       // m, a free kick's spot from the field lines
inline constexpr double kDefenseAreaDistance = 1.0;  // m, a free kick's spot from a defense area
inline constexpr double kGoalKickDistance = 1.0;   // m, a goal kick's spot from the goal line
inline constexpr double kPenaltyMarkDistance = 8.0;  // m from the goal (Division A)
inline constexpr double kPenaltyBehindDistance = 1.0;  // m, the others behind the penalty ball
inline constexpr double kPenaltyTimeS = 10.0;      // s to score a penalty

// Ball placement.
inline constexpr double kPlacementTimeS = 30.0;
inline constexpr double kPlacementTolerance = 0.15;  // m from the designated position
inline constexpr double kPlacementRobotDistance = 0.05;  // m every robot keeps after placing
inline constexpr double kPlacementLineDistance = 0.5;  // m the other team keeps from ball-target
inline constexpr int kPlacementFailures = 5;       // in a row: the team may not place this half

// Fouls and their sanctions.
inline constexpr double kCrashSpeed = 1.5;         // m/s of closing speed: the faster one crashed
inline constexpr double kCrashDrawnDifference = 0.3;  // m/s: both robots crashed
inline constexpr double kPushDistance = 0.2;       // m a robot is pushed
inline constexpr double kMaxDribbleDistance = 1.0;  // m
inline constexpr double kKeeperHoldS = 5.0;        // s the ball may stay in a defense area
inline constexpr int kFoulsPerCard = 3;            // every third foul: a yellow card
inline constexpr int kCardsPerPenalty = 3;         // every third card: a penalty for the other team
inline constexpr double kYellowCardS = 120.0;      // s of playing time
inline constexpr double kCardRemovalS = 10.0;      // s to take a robot out after a card

}  // namespace tiki::model::rules
