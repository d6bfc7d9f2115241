// The wait loop every service runs: wakes on DDS data, on timers and on shutdown, all in one thread,
// so service logic never needs locks.
//
// Lifetimes: a reader or socket handed to the loop must live until run() returns; the loop checks it
// rather than trusting a comment. A reader destroyed while the loop still runs, or a socket closed
// meanwhile, makes the loop throw std::logic_error naming it (never a call into a dead object), and
// the loop reads sockets through a descriptor of its own, so a closed one's number, reused by a new
// file, is never read from.
#pragma once

#include <netinet/in.h>

#include <cstdint>
#include <functional>
#include <memory>
#include <span>
#include <vector>

#include "tiki/common/dds.hpp"

namespace tiki {

class Loop {
 public:
  // Readers of any participant may be attached; the participant only proves DDS is up.
  explicit Loop(dds::Participant& participant);
  ~Loop();
  Loop(const Loop&) = delete;
  Loop& operator=(const Loop&) = delete;

  // Calls fn with every batch of samples the reader receives (the loop takes them all).
  template <class T, class Fn>
  void on_data(dds::Reader<T>& reader, Fn fn) {
    add_reader(reader.handle(), reader.topic().name, [&reader, fn = std::move(fn)]() mutable {
      auto samples = reader.take(256);
      if (!samples.empty()) fn(samples);
    });
  }
  // Calls fn, on the loop's thread, with every datagram that arrives on the socket (received by a
  // helper thread so the loop still sleeps on DDS). The socket must stay open until run() returns.
  using DatagramFn = std::function<void(std::span<const std::uint8_t>, const sockaddr_in& from)>;
  void on_datagram(int fd, DatagramFn fn);
  // Calls fn every period_s seconds (fixed rate; skips ahead when it fell behind).
  void every(double period_s, std::function<void()> fn);
  // Calls fn once, after delay_s seconds.
  void after(double delay_s, std::function<void()> fn);

  // Runs until stop() or a shutdown signal, then stops reading sockets; returns at once if already
  // stopped.
  void run();
  // Runs for at most duration_s (tests and tools).
  void run_for(double duration_s);
  // Runs until done() is true (checked after every wake-up, at least every 10 ms) or timeout_s
  // passed; returns done(). For tests and tools that wait for an event.
  bool run_until(const std::function<bool()>& done, double timeout_s);
  // Thread-safe.
  void stop();
  bool stopped() const;

 private:
  void add_reader(dds_entity_t reader, const char* topic, std::function<void()> handler);
  void check_readers() const;
  void stop_receivers();
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Blocks SIGINT and SIGTERM in this thread (call first in main, before any thread starts) and turns
// them into a clean stop of every Loop. Returns true once a signal arrived.
void install_shutdown_signals();
bool shutdown_requested();

}  // namespace tiki
