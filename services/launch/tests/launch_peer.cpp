// A stand-in tiki process for the launcher tests: a run_service program that does 100 work cycles a
// second, and on request exits by itself (--exit_after, --exit_code) or shuts down slowly (--linger_s).
#include <chrono>
#include <thread>

#include "tiki/common/service.hpp"

int main(int argc, char** argv) {
  tiki::Config cfg("peer", "test peer for tiki-launch");
  auto& exit_after = cfg.add("exit_after", 0.0, "s", "exit by itself after this long; 0: never");
  auto& exit_code = cfg.add("exit_code", 0, "-", "exit code when exiting by itself");
  auto& linger = cfg.add("linger_s", 0.0, "s", "how long shutting down takes after SIGTERM");
  int code = 0;
  const int rc = tiki::run_service(cfg, argc, argv, [&](tiki::Service& svc) {
    svc.loop().every(0.01, [&] { svc.cycle_done(0.001); });
    if (exit_after() > 0) {
      svc.loop().after(exit_after(), [&] {
        code = exit_code();
        svc.loop().stop();
      });
    }
    svc.run();
    if (code == 0 && linger() > 0) {
      std::this_thread::sleep_for(std::chrono::duration<double>(linger()));
    }
  });
  return rc != 0 ? rc : code;
}
