// Every topic of the table, or the chosen ones, read on one participant and handed on as JSON
// (as tiki-topic echoes a sample): what the recorder writes beside the log and the viewer shows.
#pragma once

#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"

namespace tiki {

using JsonSink = std::function<void(const std::string& topic, const nlohmann::json& sample)>;
// Whether a sample of this topic is wanted now (false: it is taken and dropped, not converted).
using JsonWanted = std::function<bool(const std::string& topic)>;

// Throws std::invalid_argument for a name that is neither in the table nor "all".
void check_topic_names(const std::set<std::string>& topics);

class JsonTopics {
 public:
  // Readers of the topics named ("all": every one) on p, attached to loop; each valid sample goes
  // to sink, while wanted (when given) says so. p and loop must outlive this.
  JsonTopics(Loop& loop, dds::Participant& p, const std::set<std::string>& topics, JsonSink sink,
             JsonWanted wanted = {});
  std::size_t readers() const { return readers_.size(); }

 private:
  JsonSink sink_;
  JsonWanted wanted_;
  std::vector<std::shared_ptr<void>> readers_;
};

}  // namespace tiki
