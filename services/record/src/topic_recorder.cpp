#include "tiki/record/topic_recorder.hpp"

#include <stdexcept>

#include <nlohmann/json.hpp>

#include "tiki/common/json.hpp"

namespace tiki::record {

TopicRecorder::TopicRecorder(Loop& loop, LogWriter& log, const std::vector<std::uint32_t>& domains,
                             const std::set<std::string>& topics, const std::string& dds_config) {
  for (const std::string& name : topics) {
    bool known = name == "all";
    std::apply([&](const auto&... t) { known = known || ((name == t.name) || ...); }, topics::all);
    if (!known) throw std::invalid_argument("no topic '" + name + "' in the table (tiki-topic list names them)");
  }
  for (const std::uint32_t domain : domains) {
    participants_.push_back(std::make_unique<dds::Participant>(domain, dds_config));
    dds::Participant& p = *participants_.back();
    std::apply([&](const auto&... t) {
      auto subscribe = [&](const auto& topic) {
        if (!topics.count("all") && !topics.count(topic.name)) return;
        using T = typename std::decay_t<decltype(topic)>::type;
        auto reader = std::make_shared<dds::Reader<T>>(p, topic);
        readers_.push_back(reader);
        loop.on_data(*reader, [this, &log, domain, name = std::string(topic.name)](std::vector<dds::Sample<T>>& samples) {
          for (auto& s : samples) {
            if (!s.valid()) continue;
            const nlohmann::json j{{"domain", domain}, {"topic", name}, {"sample", to_json(*s)}};
            const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
            log.write(now_ns(), MessageType::TikiTopicJson,
                      {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
            ++samples_;
          }
        });
      };
      (subscribe(t), ...);
    }, topics::all);
  }
}

TopicRecorder::~TopicRecorder() = default;

}  // namespace tiki::record
