#include "tiki/proto/sim_replies.hpp"

#include "ssl_simulation_control.pb.h"
#include "ssl_simulation_deployed.pb.h"
#include "ssl_simulation_robot_feedback.pb.h"

namespace tiki::proto {

namespace {

// Partial parses: ids are checked by the caller, and protobuf would log every packet missing a
// required field.
template <class Message>
bool parse(Message& m, std::span<const std::uint8_t> bytes) {
  return m.ParsePartialFromArray(bytes.data(), static_cast<int>(bytes.size()));
}

// One error from whichever parses worked (deployed first: it is what the simulators send).
SimError error_at(const ssl::deployed::SimulatorError* d, const ssl::SimulatorError* l) {
  SimError e;
  if (d != nullptr && d->has_code()) e.code = d->code();
  else if (l != nullptr && l->has_code()) e.code = l->code();
  if (d != nullptr && d->has_message()) e.message = d->message();
  else if (l != nullptr && l->has_message()) e.message = l->message();
  else if (l != nullptr && l->has_unsupported_capability()) {
    e.message = "unsupported " + ssl::SimulatorCapability_Name(l->unsupported_capability());
  }
  return e;
}

template <class D, class L>
std::vector<SimError> errors_of(const D* d, const L* l) {
  std::vector<SimError> out;
  const int n = d != nullptr ? d->errors_size() : l->errors_size();
  for (int i = 0; i < n; ++i) {
    out.push_back(error_at(d != nullptr ? &d->errors(i) : nullptr,
                           l != nullptr ? &l->errors(i) : nullptr));
  }
  return out;
}

}  // namespace

std::string SimError::text() const {
  return (code.empty() ? std::string("no code") : code) + ": " +
         (message.empty() ? std::string("no message") : message);
}

std::optional<RobotReply> read_robot_control_response(std::span<const std::uint8_t> bytes) {
  ssl::deployed::RobotControlResponse d;
  ssl::RobotControlResponse l;
  const bool d_ok = parse(d, bytes), l_ok = parse(l, bytes);
  if (!d_ok && !l_ok) return std::nullopt;
  RobotReply out;
  const int n = d_ok ? d.feedback_size() : l.feedback_size();
  for (int i = 0; i < n; ++i) {
    SimFeedback f;
    if (d_ok && d.feedback(i).has_id()) {
      f.id = d.feedback(i).id();
      f.dribbler_ball_contact = d.feedback(i).dribbler_ball_contact();
    } else if (l_ok && l.feedback(i).id().has_id()) {
      f.id = l.feedback(i).id().id();
      f.team = l.feedback(i).id().team();
      f.dribbler_ball_contact = l.feedback(i).dribbler_ball_contact();
    } else {
      out.without_id++;
      continue;
    }
    out.feedback.push_back(f);
  }
  out.errors = errors_of(d_ok ? &d : nullptr, l_ok ? &l : nullptr);
  return out;
}

std::optional<std::vector<SimError>> read_simulator_response(std::span<const std::uint8_t> bytes) {
  ssl::deployed::SimulatorResponse d;
  ssl::SimulatorResponse l;
  const bool d_ok = parse(d, bytes), l_ok = parse(l, bytes);
  if (!d_ok && !l_ok) return std::nullopt;
  return errors_of(d_ok ? &d : nullptr, l_ok ? &l : nullptr);
}

}  // namespace tiki::proto
