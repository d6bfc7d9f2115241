// The one place where tiki-topic turns a topic's name into its C type: every command dispatches
// through for_each_topic / with_topic over tiki::topics::all, so a topic added to the table is
// listed, echoed and measured without another line here.
#pragma once

#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include "tiki/idl/topics.hpp"

namespace tiki::topic {

// Calls fn(topic) for every entry of the table, in its order.
template <class Fn>
void for_each_topic(Fn&& fn) {
  std::apply([&](const auto&... t) { (fn(t), ...); }, topics::all);
}

// Calls fn(topic) for the entry named `name` (a leading '/' is ignored, as ROS users type it);
// false when the table has no such topic.
template <class Fn>
bool with_topic(std::string_view name, Fn&& fn) {
  if (!name.empty() && name.front() == '/') name.remove_prefix(1);
  return std::apply([&](const auto&... t) { return ((name == t.name ? (fn(t), true) : false) || ...); },
                    topics::all);
}

std::vector<std::string> topic_names();
// The DDS type name of a table entry ("tiki::msg::WorldState").
std::string type_name(const dds_topic_descriptor_t* descriptor);
// One line: "best-effort, volatile, keep-last 4, deadline 100 ms, ...".
std::string qos_summary(const topics::Qos& qos);

}  // namespace tiki::topic
