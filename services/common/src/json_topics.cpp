#include "tiki/common/json_topics.hpp"

#include <stdexcept>
#include <tuple>

#include "tiki/common/json.hpp"

namespace tiki {

void check_topic_names(const std::set<std::string>& topics) {
  for (const std::string& name : topics) {
    bool known = name == "all";
    std::apply([&](const auto&... t) { known = known || ((name == t.name) || ...); }, topics::all);
    if (!known) throw std::invalid_argument("no topic '" + name + "' in the table (tiki-topic list names them)");
  }
}

JsonTopics::JsonTopics(Loop& loop, dds::Participant& p, const std::set<std::string>& topics, JsonSink sink,
                       JsonWanted wanted)
    : sink_(std::move(sink)), wanted_(std::move(wanted)) {
  check_topic_names(topics);
  std::apply([&](const auto&... t) {
    auto subscribe = [&](const auto& topic) {
      if (!topics.count("all") && !topics.count(topic.name)) return;
      using T = typename std::decay_t<decltype(topic)>::type;
      auto reader = std::make_shared<dds::Reader<T>>(p, topic);
      readers_.push_back(reader);
      loop.on_data(*reader, [this, name = std::string(topic.name)](std::vector<dds::Sample<T>>& samples) {
        if (wanted_ && !wanted_(name)) return;
        for (auto& s : samples) {
          if (s.valid()) sink_(name, to_json(*s));
        }
      });
    };
    (subscribe(t), ...);
  }, topics::all);
}

}  // namespace tiki
