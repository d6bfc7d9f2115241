// The runtime every tiki process shares: config and flags, logging, SIGINT/SIGTERM, the DDS
// participant on the team's domain, the wait loop, system/status once a second, live parameters.
//
//   int main(int argc, char** argv) {
//     tiki::Config cfg("skills", "turns intents into velocity commands");
//     auto& gain = cfg.add("gain", 2.0, "1/s", "position gain", true);
//     return tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
//       tiki::dds::Reader<...> in(svc.participant(), tiki::topics::world_state);
//       svc.loop().on_data(in, [&](auto& samples) { ...; svc.cycle_done(latency_s); });
//       svc.run();
//     });
//   }
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

#include "tiki/common/config.hpp"
#include "tiki/common/dds.hpp"
#include "tiki/common/loop.hpp"

namespace tiki {

class Service {
 public:
  Service(Config& config, std::uint32_t domain, std::string instance, const std::string& dds_config);
  ~Service();

  Config& config() { return config_; }
  dds::Participant& participant() { return *participant_; }
  Loop& loop() { return *loop_; }
  const std::string& name() const { return config_.name(); }
  const std::string& instance() const { return instance_; }

  // One unit of work done (a frame handled, a command sent); latency_s: from its input's time to
  // now, negative when not meaningful. Feeds loop period and latency in system/status.
  void cycle_done(double latency_s = -1.0);
  // Reports a degraded state with a reason in system/status (empty message: running again).
  void set_degraded(const std::string& message);
  // What system/status's message says while not degraded (e.g. the input source followed).
  void set_note(const std::string& message);

  // Runs the loop until shutdown; publishes the final status.
  void run();

 private:
  void publish_status();
  struct Impl;
  Config& config_;
  std::string instance_;
  std::unique_ptr<dds::Participant> participant_;
  std::unique_ptr<Loop> loop_;
  std::unique_ptr<Impl> impl_;
};

// Declares the common parameters (domain, instance, dds_config, log_level), loads config and flags,
// sets up logging and signals, builds the Service and calls body. Returns the process exit code:
// 0 after a clean shutdown or --help, 2 for bad configuration (also a ConfigError or another
// std::invalid_argument from body), 1 when body throws anything else.
int run_service(Config& config, int argc, char** argv, const std::function<void(Service&)>& body);

// Logging set-up shared with the tools: "[time] [name] level: message" on stderr.
void setup_logging(const std::string& name, const std::string& level);

}  // namespace tiki
