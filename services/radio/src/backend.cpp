#include "tiki/radio/backend.hpp"

namespace tiki::radio {

tiki_msg_RobotFeedback to_msg(const Feedback& f) {
  tiki_msg_RobotFeedback m{};
  m.robot_id = f.id;
  m.ball_in_dribbler = f.ball_in_dribbler;
  m.battery = f.battery_v;
  m.capacitor = f.capacitor_v;
  m.kick_done = f.kick_done;
  m.packets_lost = f.packets_lost;
  m.t_received = f.t_received;
  return m;
}

}  // namespace tiki::radio
