#include "tiki/record/topic_recorder.hpp"

#include <nlohmann/json.hpp>

namespace tiki::record {

TopicRecorder::TopicRecorder(Loop& loop, LogWriter& log, const std::vector<std::uint32_t>& domains,
                             const std::set<std::string>& topics, const std::string& dds_config) {
  check_topic_names(topics);
  for (const std::uint32_t domain : domains) {
    participants_.push_back(std::make_unique<dds::Participant>(domain, dds_config));
    taps_.push_back(std::make_unique<JsonTopics>(loop, *participants_.back(), topics,
                                                 [this, &log, domain](const std::string& topic, const nlohmann::json& sample) {
      const nlohmann::json j{{"domain", domain}, {"topic", topic}, {"sample", sample}};
      const std::string text = j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
      log.write(now_ns(), MessageType::TikiTopicJson, {reinterpret_cast<const std::uint8_t*>(text.data()), text.size()});
      ++samples_;
    }));
  }
}

TopicRecorder::~TopicRecorder() = default;

}  // namespace tiki::record
