#include "tiki/common/dds.hpp"

#include <map>
#include <mutex>
#include <stdexcept>

#include <spdlog/spdlog.h>

#ifndef TIKI_DEPLOY_DIR
#error "TIKI_DEPLOY_DIR must name the deploy/ folder"
#endif

namespace tiki::dds {

std::uint64_t Events::problems() const {
  return deadline_missed + liveliness_lost + incompatible_qos + sample_lost + sample_rejected;
}

Events& dds_events() {
  static Events events;
  return events;
}

std::string default_config_path() { return TIKI_DEPLOY_DIR "/cyclonedds/loopback.xml"; }

dds_return_t check(dds_return_t rc, const char* what) {
  if (rc < 0) throw std::runtime_error(std::string("DDS: ") + what + ": " + dds_strretcode(rc));
  return rc;
}

namespace {

// A process may hold several participants on one domain (tests, tools watching many topics); the
// domain is created once, with the explicit configuration, and deleted with its last participant.
struct DomainRegistry {
  std::mutex mutex;
  std::map<std::uint32_t, std::pair<dds_entity_t, int>> domains;  // id -> (entity, users)
};
DomainRegistry& registry() {
  static DomainRegistry r;
  return r;
}

dds_duration_t to_duration(double seconds) { return static_cast<dds_duration_t>(seconds * 1e9); }

const char* side(const EntityLabel* l) { return l->is_writer ? "writer" : "reader"; }

// At most one listener line per entity and second; the counters see every event.
bool may_log(EntityLabel* l) {
  const auto now_ms = static_cast<std::int64_t>(dds_time() / 1000000);
  auto last = l->last_log_ms.load();
  return now_ms - last >= 1000 && l->last_log_ms.compare_exchange_strong(last, now_ms);
}

const char* policy_name(dds_qos_policy_id_t id) {
  switch (id) {
    case DDS_DURABILITY_QOS_POLICY_ID: return "durability";
    case DDS_DEADLINE_QOS_POLICY_ID: return "deadline";
    case DDS_OWNERSHIP_QOS_POLICY_ID: return "ownership";
    case DDS_LIVELINESS_QOS_POLICY_ID: return "liveliness";
    case DDS_RELIABILITY_QOS_POLICY_ID: return "reliability";
    case DDS_HISTORY_QOS_POLICY_ID: return "history";
    case DDS_DATA_REPRESENTATION_QOS_POLICY_ID: return "data representation";
    case DDS_TYPE_CONSISTENCY_ENFORCEMENT_QOS_POLICY_ID: return "type consistency";
    default: return "other";
  }
}

void on_offered_deadline_missed(dds_entity_t, dds_offered_deadline_missed_status_t st, void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  dds_events().deadline_missed++;
  if (may_log(l)) {
    spdlog::warn("dds: {} {}: offered deadline missed ({} in all)", side(l), l->topic,
                 st.total_count);
  }
}
void on_requested_deadline_missed(dds_entity_t, dds_requested_deadline_missed_status_t st, void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  dds_events().deadline_missed++;
  if (may_log(l)) {
    spdlog::warn("dds: {} {}: requested deadline missed ({} in all)", side(l), l->topic,
                 st.total_count);
  }
}
void on_offered_incompatible_qos(dds_entity_t, dds_offered_incompatible_qos_status_t st, void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  dds_events().incompatible_qos++;
  spdlog::error("dds: {} {}: a reader asks for QoS this writer cannot offer ({}, {} in all)",
                side(l), l->topic, policy_name(static_cast<dds_qos_policy_id_t>(st.last_policy_id)), st.total_count);
}
void on_requested_incompatible_qos(dds_entity_t, dds_requested_incompatible_qos_status_t st,
                                   void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  dds_events().incompatible_qos++;
  spdlog::error("dds: {} {}: a writer offers QoS this reader cannot accept ({}, {} in all)",
                side(l), l->topic, policy_name(static_cast<dds_qos_policy_id_t>(st.last_policy_id)), st.total_count);
}
void on_liveliness_lost(dds_entity_t, dds_liveliness_lost_status_t st, void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  dds_events().liveliness_lost++;
  spdlog::warn("dds: {} {}: liveliness lost ({} in all)", side(l), l->topic, st.total_count);
}
void on_liveliness_changed(dds_entity_t, dds_liveliness_changed_status_t st, void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  if (st.not_alive_count_change > 0 || (st.alive_count_change < 0 && st.not_alive_count_change == 0)) {
    dds_events().writers_not_alive++;
    spdlog::debug("dds: {} {}: a writer stopped being alive ({} alive)", side(l), l->topic,
                 st.alive_count);
  }
}
void on_sample_lost(dds_entity_t, dds_sample_lost_status_t st, void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  if (l->exclusive) return;  // a weaker writer's sample, dropped by design
  dds_events().sample_lost++;
  if (may_log(l)) spdlog::warn("dds: {} {}: sample lost ({} in all)", side(l), l->topic, st.total_count);
}
void on_sample_rejected(dds_entity_t, dds_sample_rejected_status_t st, void* arg) {
  auto* l = static_cast<EntityLabel*>(arg);
  dds_events().sample_rejected++;
  if (may_log(l)) {
    spdlog::warn("dds: {} {}: sample rejected (reason {}, {} in all)", side(l), l->topic,
                 static_cast<int>(st.last_reason), st.total_count);
  }
}

}  // namespace

dds_listener_t* make_status_listener(EntityLabel* label) {
  dds_listener_t* l = dds_create_listener(label);
  if (label->is_writer) {
    dds_lset_offered_deadline_missed(l, on_offered_deadline_missed);
    dds_lset_offered_incompatible_qos(l, on_offered_incompatible_qos);
    dds_lset_liveliness_lost(l, on_liveliness_lost);
  } else {
    dds_lset_requested_deadline_missed(l, on_requested_deadline_missed);
    dds_lset_requested_incompatible_qos(l, on_requested_incompatible_qos);
    dds_lset_liveliness_changed(l, on_liveliness_changed);
    dds_lset_sample_lost(l, on_sample_lost);
    dds_lset_sample_rejected(l, on_sample_rejected);
  }
  return l;
}

dds_qos_t* make_qos(const topics::Qos& q, bool for_writer, std::int32_t ownership_strength) {
  dds_qos_t* qos = dds_create_qos();
  dds_qset_reliability(qos,
                       q.reliability == topics::Reliability::Reliable ? DDS_RELIABILITY_RELIABLE
                                                                      : DDS_RELIABILITY_BEST_EFFORT,
                       DDS_MSECS(100));
  dds_qset_durability(qos, q.durability == topics::Durability::TransientLocal
                               ? DDS_DURABILITY_TRANSIENT_LOCAL
                               : DDS_DURABILITY_VOLATILE);
  dds_qset_history(qos, DDS_HISTORY_KEEP_LAST, q.depth);
  if (q.deadline_s > 0) dds_qset_deadline(qos, to_duration(q.deadline_s));
  dds_qset_ownership(qos, q.ownership == topics::Ownership::Exclusive ? DDS_OWNERSHIP_EXCLUSIVE
                                                                       : DDS_OWNERSHIP_SHARED);
  if (for_writer && q.ownership == topics::Ownership::Exclusive) {
    dds_qset_ownership_strength(qos, ownership_strength);
  }
  dds_qset_liveliness(qos,
                      q.liveliness == topics::Liveliness::ManualByTopic
                          ? DDS_LIVELINESS_MANUAL_BY_TOPIC
                          : DDS_LIVELINESS_AUTOMATIC,
                      to_duration(q.lease_s));
  if (for_writer) {
    // A writer that goes away unregisters its instances; readers then see them "no writers".
    dds_qset_writer_data_lifecycle(qos, false);
  }
  return qos;
}

Participant::Participant(std::uint32_t domain_id, const std::string& config_path)
    : domain_id_(domain_id), config_path_(config_path) {
  {
    auto& r = registry();
    std::lock_guard lock(r.mutex);
    auto it = r.domains.find(domain_id);
    if (it == r.domains.end()) {
      // Comma-separated files, which Cyclone merges in order.
      std::string uri;
      for (std::size_t at = 0; at <= config_path.size();) {
        const auto comma = std::min(config_path.find(',', at), config_path.size());
        const std::string file = config_path.substr(at, comma - at);
        if (!file.empty()) uri += (uri.empty() ? "" : ",") + (file.rfind("file://", 0) == 0 ? file : "file://" + file);
        at = comma + 1;
      }
      dds_entity_t d = dds_create_domain(domain_id, uri.c_str());
      check(d, ("create domain with " + config_path).c_str());
      r.domains[domain_id] = {d, 1};
    } else {
      it->second.second++;
    }
  }
  participant_ = dds_create_participant(domain_id, nullptr, nullptr);
  if (participant_ < 0) {
    auto rc = participant_;
    participant_ = 0;
    check(rc, "create participant");
  }
}

Participant::~Participant() {
  if (participant_ > 0) dds_delete(participant_);
  auto& r = registry();
  std::lock_guard lock(r.mutex);
  auto it = r.domains.find(domain_id_);
  if (it != r.domains.end() && --it->second.second == 0) {
    dds_delete(it->second.first);
    r.domains.erase(it);
  }
}

dds_entity_t Participant::topic(const char* name, const dds_topic_descriptor_t* descriptor) {
  for (auto& [n, t] : topics_) {
    if (n == name) return t;
  }
  dds_entity_t t = check(dds_create_topic(participant_, descriptor, name, nullptr, nullptr),
                         (std::string("create topic ") + name).c_str());
  topics_.emplace_back(name, t);
  return t;
}

void log_write_failure(const char* topic, const char* what, dds_return_t rc) {
  dds_events().sample_rejected++;
  spdlog::warn("dds: writer {}: {} failed: {}", topic, what, dds_strretcode(rc));
}

}  // namespace tiki::dds
