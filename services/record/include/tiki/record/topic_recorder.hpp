// tiki's own DDS topics beside the league's log, in a second file of the league's format (its
// header and message layout, so the league's tools open it; the type is tiki's, unknown to them):
// each sample one message of type TikiTopicJson (1000, tiki's extension), its bytes the JSON
// object {"domain": D, "topic": "world/state", "sample": {...}} (the sample as tiki-topic echoes it).
#pragma once

#include <memory>
#include <set>
#include <string>
#include <vector>

#include "tiki/common/dds.hpp"
#include "tiki/common/json_topics.hpp"
#include "tiki/common/loop.hpp"
#include "tiki/record/log_file.hpp"

namespace tiki::record {

class TopicRecorder {
 public:
  // Every topic of the table named in `topics` ("all": every one) on each domain, into log; the
  // readers are attached to loop, which must not outlive this. A name not in the table throws
  // std::invalid_argument.
  TopicRecorder(Loop& loop, LogWriter& log, const std::vector<std::uint32_t>& domains,
                const std::set<std::string>& topics, const std::string& dds_config);
  ~TopicRecorder();
  TopicRecorder(const TopicRecorder&) = delete;
  TopicRecorder& operator=(const TopicRecorder&) = delete;
  std::uint64_t samples() const { return samples_; }
  std::size_t readers() const {
    std::size_t n = 0;
    for (const auto& t : taps_) n += t->readers();
    return n;
  }

 private:
  std::vector<std::unique_ptr<dds::Participant>> participants_;
  std::vector<std::unique_ptr<JsonTopics>> taps_;
  std::uint64_t samples_ = 0;
};

}  // namespace tiki::record
