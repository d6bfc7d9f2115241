#include "tiki/common/service.hpp"

#include <unistd.h>

#include <cstdio>

#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>

#include "tiki/common/bad_input.hpp"
#include "tiki/common/clock.hpp"
#include "tiki/common/seq.hpp"

namespace tiki {

struct Service::Impl {
  std::unique_ptr<dds::Writer<tiki_msg_ServiceStatus>> status;
  std::unique_ptr<dds::Reader<tiki_msg_ParameterUpdate>> params;
  double t_start = steady_s();
  std::uint64_t cycles = 0;
  // Since the last status: for mean loop period and latency.
  std::uint64_t window_cycles = 0;
  double window_start = steady_s();
  double latency_sum = 0;
  std::uint64_t latency_n = 0;
  std::string degraded;
  std::string note;
  bool running = false;  // the loop has started
  bool stopping = false;
  std::string host;
};

Service::Service(Config& config, std::uint32_t domain, std::string instance,
                 const std::string& dds_config)
    : config_(config), instance_(std::move(instance)), impl_(std::make_unique<Impl>()) {
  participant_ = std::make_unique<dds::Participant>(domain, dds_config);
  loop_ = std::make_unique<Loop>(*participant_);
  impl_->status = std::make_unique<dds::Writer<tiki_msg_ServiceStatus>>(*participant_,
                                                                        topics::system_status);
  impl_->params = std::make_unique<dds::Reader<tiki_msg_ParameterUpdate>>(*participant_,
                                                                          topics::system_parameter);
  char host[65] = {};
  gethostname(host, sizeof host - 1);
  impl_->host = host;

  loop_->on_data(*impl_->params, [this](std::vector<dds::Sample<tiki_msg_ParameterUpdate>>& samples) {
    for (auto& s : samples) {
      if (!s.valid()) continue;
      const std::string target = str(s->service);
      if (target != name() && target != "*") continue;
      const std::string key = str(s->name), value = str(s->value);
      std::string why;
      if (config_.set_live(key, value, &why)) {
        spdlog::info("parameter {} = {} (from {})", key, value, str(s->sender));
      } else if (target == name()) {
        spdlog::warn("parameter update {} = {} from {} refused: {}", key, value, str(s->sender), why);
      }
    }
  });
  loop_->every(1.0, [this] { publish_status(); });
  spdlog::info("started on DDS domain {} as {} (config {})", domain, instance_,
               config_.config_file().empty() ? "defaults" : config_.config_file());
}

Service::~Service() = default;

void Service::cycle_done(double latency_s) {
  impl_->cycles++;
  impl_->window_cycles++;
  if (latency_s >= 0) {
    impl_->latency_sum += latency_s;
    impl_->latency_n++;
  }
}

void Service::set_degraded(const std::string& message) {
  if (message != impl_->degraded) {
    if (message.empty()) spdlog::info("running normally again");
    else spdlog::warn("degraded: {}", message);
  }
  impl_->degraded = message;
}

void Service::set_note(const std::string& message) { impl_->note = message; }

void Service::publish_status() {
  tiki_msg_ServiceStatus st{};
  set_str(st.name, name());
  set_str(st.instance, instance_);
  if (impl_->stopping) st.state = tiki_msg_SERVICE_STOPPING;
  else if (!impl_->degraded.empty()) st.state = tiki_msg_SERVICE_DEGRADED;
  else if (!impl_->running) st.state = tiki_msg_SERVICE_STARTING;
  else st.state = tiki_msg_SERVICE_RUNNING;
  st.pid = static_cast<std::uint32_t>(getpid());
  set_str(st.host, impl_->host);
  st.t = now_s();
  const double now = steady_s();
  st.uptime = now - impl_->t_start;
  const double window = now - impl_->window_start;
  st.loop_period = impl_->window_cycles > 0 ? window / static_cast<double>(impl_->window_cycles) : 0;
  st.latency = impl_->latency_n > 0 ? impl_->latency_sum / static_cast<double>(impl_->latency_n) : 0;
  st.cycles = impl_->cycles;
  st.errors = bad_input_total() + dds::dds_events().problems();
  set_str(st.message, impl_->degraded.empty() ? impl_->note : impl_->degraded);
  impl_->status->write(st);
  impl_->window_cycles = 0;
  impl_->window_start = now;
  impl_->latency_sum = 0;
  impl_->latency_n = 0;
}

void Service::run() {
  impl_->running = true;
  publish_status();
  loop_->run();
  impl_->stopping = true;
  publish_status();
  spdlog::info("stopped after {} cycles", impl_->cycles);
}

void setup_logging(const std::string& name, const std::string& level) {
  auto logger = spdlog::stderr_color_mt(name);
  spdlog::set_default_logger(logger);
  spdlog::set_pattern("[%H:%M:%S.%e] [%n] %l: %v");
  spdlog::set_level(spdlog::level::from_str(level));
}

int run_service(Config& config, int argc, char** argv, const std::function<void(Service&)>& body) {
  auto& domain = config.add("domain", 0, "-", "DDS domain id of our team's stack");
  auto& instance = config.add("instance", config.name(), "-",
                              "instance name, unique per process (a standby needs its own)");
  config.per_process("instance");
  auto& dds_config = config.add("dds_config", dds::default_config_path(), "path",
                                "Cyclone DDS configuration (the default stays on loopback); several files, "
                                "comma-separated, are merged in order (a venue's network, then DDS Security)");
  auto& log_level = config.add("log_level", "info", "-", "trace, debug, info, warn or error");
  if (!config.load(argc, argv)) {
    std::fprintf(stderr, "tiki-%s: %s\n", config.name().c_str(), config.error().c_str());
    return 2;
  }
  if (config.help_requested()) {
    std::fputs(config.help().c_str(), stdout);
    return 0;
  }
  if (config.defaults_requested()) {
    std::fputs(config.file_text().c_str(), stdout);
    return 0;
  }
  if (config.print_requested()) {
    std::fputs(config.dump().c_str(), stdout);
    return 0;
  }
  setup_logging(instance(), log_level());
  install_shutdown_signals();
  try {
    Service svc(config, static_cast<std::uint32_t>(domain()), instance(), dds_config());
    spdlog::debug("configuration:\n{}", config.dump());
    body(svc);
  } catch (const std::invalid_argument& e) {
    spdlog::critical("bad configuration: {}", e.what());
    return 2;
  } catch (const std::exception& e) {
    spdlog::critical("fatal: {}", e.what());
    return 1;
  }
  return 0;
}

}  // namespace tiki
