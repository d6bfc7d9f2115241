// A small RAII layer over Cyclone DDS's C API: participant, typed writer and reader, samples that own
// their contents. QoS comes only from the topic table (tiki/idl/topics.hpp). DDS status events
// (deadline missed, liveliness changes, incompatible QoS, lost or rejected samples) are logged and
// counted per process (dds_events()).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstring>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <dds/dds.h>

#include "tiki/idl/topics.hpp"

namespace tiki::dds {

// Process-wide counts of DDS status events.
struct Events {
  std::atomic<std::uint64_t> deadline_missed{0};
  std::atomic<std::uint64_t> liveliness_lost{0};     // a writer of ours was not alive in time
  std::atomic<std::uint64_t> writers_not_alive{0};   // a remote writer we read from stopped being alive
  std::atomic<std::uint64_t> incompatible_qos{0};
  std::atomic<std::uint64_t> sample_lost{0};         // not counting exclusive-ownership drops
  std::atomic<std::uint64_t> sample_rejected{0};
  std::uint64_t problems() const;  // everything above except liveliness changes of others
};
Events& dds_events();

// The loopback-only Cyclone DDS configuration every process uses unless told otherwise.
std::string default_config_path();

// Throws std::runtime_error with the DDS error text when rc < 0.
dds_return_t check(dds_return_t rc, const char* what);

// One participant on one domain, configured explicitly (never from Cyclone's built-in defaults):
// config_path is a file, or several comma-separated that Cyclone merges in order (a venue's network,
// then DDS Security). The first participant of a domain in the process sets its configuration.
class Participant {
 public:
  explicit Participant(std::uint32_t domain_id, const std::string& config_path = default_config_path());
  ~Participant();
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;

  dds_entity_t handle() const { return participant_; }
  std::uint32_t domain_id() const { return domain_id_; }
  // The Cyclone DDS configuration it was made with (for more participants made alike).
  const std::string& config_path() const { return config_path_; }

  // The DDS topic entity of a table entry (created once per participant).
  dds_entity_t topic(const char* name, const dds_topic_descriptor_t* descriptor);

 private:
  std::uint32_t domain_id_;
  std::string config_path_;
  dds_entity_t participant_ = 0;
  std::vector<std::pair<std::string, dds_entity_t>> topics_;
};

// Builds the DDS QoS of a table entry; ownership strength only matters for exclusive writers.
dds_qos_t* make_qos(const topics::Qos& qos, bool for_writer, std::int32_t ownership_strength = 0);

// What a listener needs to name the entity it reports on.
struct EntityLabel {
  std::string topic;
  bool is_writer;
  // Under exclusive ownership a reader drops the weaker writers' samples as "lost": expected.
  bool exclusive = false;
  std::atomic<std::int64_t> last_log_ms{-1000000};  // listener lines are rate-limited per entity
};
dds_listener_t* make_status_listener(EntityLabel* label);

template <class T>
std::unique_ptr<EntityLabel> make_label(const topics::Topic<T>& topic, bool is_writer) {
  auto l = std::make_unique<EntityLabel>();
  l->topic = topic.name;
  l->is_writer = is_writer;
  l->exclusive = topic.qos.ownership == topics::Ownership::Exclusive;
  return l;
}

// A sample of T that owns its sequences: they are freed with the topic's descriptor.
template <class T>
class Sample {
 public:
  Sample() { std::memset(&data_, 0, sizeof data_); std::memset(&info_, 0, sizeof info_); }
  explicit Sample(const dds_topic_descriptor_t* d) : Sample() { descriptor_ = d; }
  ~Sample() { reset(); }
  Sample(Sample&& o) noexcept : data_(o.data_), info_(o.info_), descriptor_(o.descriptor_) {
    std::memset(&o.data_, 0, sizeof o.data_);
  }
  Sample& operator=(Sample&& o) noexcept {
    if (this != &o) {
      reset();
      data_ = o.data_;
      info_ = o.info_;
      descriptor_ = o.descriptor_;
      std::memset(&o.data_, 0, sizeof o.data_);
    }
    return *this;
  }
  Sample(const Sample&) = delete;
  Sample& operator=(const Sample&) = delete;

  T& operator*() { return data_; }
  const T& operator*() const { return data_; }
  T* operator->() { return &data_; }
  const T* operator->() const { return &data_; }
  T* get() { return &data_; }
  const dds_sample_info_t& info() const { return info_; }
  dds_sample_info_t* info_ptr() { return &info_; }
  bool valid() const { return info_.valid_data; }
  // Source time stamp in seconds (writer's clock).
  double source_time() const { return static_cast<double>(info_.source_timestamp) * 1e-9; }

 private:
  void reset() {
    if (descriptor_ != nullptr) dds_sample_free(&data_, descriptor_, DDS_FREE_CONTENTS);
    std::memset(&data_, 0, sizeof data_);
  }
  T data_;
  dds_sample_info_t info_;
  const dds_topic_descriptor_t* descriptor_ = nullptr;
};

// Options a process may set per writer.
struct WriterOptions {
  std::int32_t ownership_strength = 0;  // exclusive topics: the strongest live writer wins
};

template <class T>
class Writer {
 public:
  Writer(Participant& participant, const topics::Topic<T>& topic, WriterOptions options = {})
      : label_(make_label(topic, true)), topic_(topic) {
    dds_qos_t* qos = make_qos(topic.qos, true, options.ownership_strength);
    dds_listener_t* listener = make_status_listener(label_.get());
    writer_ = dds_create_writer(participant.handle(), participant.topic(topic.name, topic.descriptor),
                                qos, listener);
    dds_delete_listener(listener);
    dds_delete_qos(qos);
    check(writer_, "create writer");
  }
  ~Writer() { if (writer_ > 0) dds_delete(writer_); }
  Writer(const Writer&) = delete;
  Writer& operator=(const Writer&) = delete;

  // Writes one sample; false (and a log line) when DDS refuses it.
  bool write(const T& sample) { return ok(dds_write(writer_, &sample), "write"); }
  // Tells readers this writer no longer updates the instance with the key of `key_holder`.
  bool unregister(const T& key_holder) {
    return ok(dds_unregister_instance(writer_, &key_holder), "unregister");
  }
  bool dispose(const T& key_holder) { return ok(dds_dispose(writer_, &key_holder), "dispose"); }
  void assert_liveliness() { dds_assert_liveliness(writer_); }
  // Number of readers currently matched.
  std::uint32_t matched_readers() const {
    dds_publication_matched_status_t st{};
    dds_get_publication_matched_status(writer_, &st);
    return st.current_count;
  }
  dds_entity_t handle() const { return writer_; }
  const topics::Topic<T>& topic() const { return topic_; }

 private:
  bool ok(dds_return_t rc, const char* what);
  std::unique_ptr<EntityLabel> label_;
  topics::Topic<T> topic_;
  dds_entity_t writer_ = 0;
};

void log_write_failure(const char* topic, const char* what, dds_return_t rc);

template <class T>
bool Writer<T>::ok(dds_return_t rc, const char* what) {
  if (rc >= 0) return true;
  log_write_failure(topic_.name, what, rc);
  return false;
}

template <class T>
class Reader {
 public:
  Reader(Participant& participant, const topics::Topic<T>& topic)
      : label_(make_label(topic, false)), topic_(topic) {
    dds_qos_t* qos = make_qos(topic.qos, false);
    dds_listener_t* listener = make_status_listener(label_.get());
    reader_ = dds_create_reader(participant.handle(), participant.topic(topic.name, topic.descriptor),
                                qos, listener);
    dds_delete_listener(listener);
    dds_delete_qos(qos);
    check(reader_, "create reader");
  }
  ~Reader() { if (reader_ > 0) dds_delete(reader_); }
  Reader(const Reader&) = delete;
  Reader& operator=(const Reader&) = delete;

  // Takes (removes) up to max samples, valid or not (see Sample::valid and info()).
  std::vector<Sample<T>> take(std::size_t max = 64) { return fetch(max, true, std::nullopt); }
  // Reads (leaves in the cache) up to max samples.
  std::vector<Sample<T>> read(std::size_t max = 64) { return fetch(max, false, std::nullopt); }
  // The same, for the one instance whose key fields match key_holder (none when it is unknown).
  std::vector<Sample<T>> take_instance(const T& key_holder, std::size_t max = 64) {
    return fetch(max, true, dds_lookup_instance(reader_, &key_holder));
  }
  std::vector<Sample<T>> read_instance(const T& key_holder, std::size_t max = 64) {
    return fetch(max, false, dds_lookup_instance(reader_, &key_holder));
  }
  // Takes everything and keeps the newest valid sample, if any.
  std::optional<Sample<T>> take_latest() {
    std::optional<Sample<T>> latest;
    for (auto& s : take(256)) {
      if (s.valid()) latest = std::move(s);
    }
    return latest;
  }
  std::uint32_t matched_writers() const {
    dds_subscription_matched_status_t st{};
    dds_get_subscription_matched_status(reader_, &st);
    return st.current_count;
  }
  dds_entity_t handle() const { return reader_; }
  const topics::Topic<T>& topic() const { return topic_; }

 private:
  // Usually a sample or two waits: taking happens in small batches, so that a call asking for up to
  // 256 does not prepare 256 buffers each time. A read (which leaves samples in place) is one call.
  static constexpr std::size_t kBatch = 8;

  std::vector<Sample<T>> fetch(std::size_t max, bool take_them,
                               std::optional<dds_instance_handle_t> instance) {
    std::vector<Sample<T>> out;
    if (max == 0 || (instance && *instance == DDS_HANDLE_NIL)) return out;
    while (out.size() < max) {
      const std::size_t want = take_them ? std::min(kBatch, max - out.size()) : max;
      const std::size_t got = fetch_batch(want, take_them, instance, out);
      if (!take_them || got < want) break;
    }
    return out;
  }

  std::size_t fetch_batch(std::size_t n, bool take_them, std::optional<dds_instance_handle_t> instance,
                          std::vector<Sample<T>>& out) {
    std::vector<Sample<T>> buf;
    buf.reserve(n);
    for (std::size_t i = 0; i < n; ++i) buf.emplace_back(topic_.descriptor);
    std::vector<void*> ptrs(n);
    std::vector<dds_sample_info_t> infos(n);
    for (std::size_t i = 0; i < n; ++i) ptrs[i] = buf[i].get();
    const auto n32 = static_cast<std::uint32_t>(n);
    dds_return_t got;
    if (instance) {
      got = take_them ? dds_take_instance(reader_, ptrs.data(), infos.data(), n, n32, *instance)
                      : dds_read_instance(reader_, ptrs.data(), infos.data(), n, n32, *instance);
    } else {
      got = take_them ? dds_take(reader_, ptrs.data(), infos.data(), n, n32)
                      : dds_read(reader_, ptrs.data(), infos.data(), n, n32);
    }
    if (got <= 0) return 0;
    for (dds_return_t i = 0; i < got; ++i) {
      const auto k = static_cast<std::size_t>(i);
      *buf[k].info_ptr() = infos[k];
      out.push_back(std::move(buf[k]));
    }
    return static_cast<std::size_t>(got);
  }

  std::unique_ptr<EntityLabel> label_;
  topics::Topic<T> topic_;
  dds_entity_t reader_ = 0;
};

}  // namespace tiki::dds
