#include "tiki/common/loop.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>

#include <spdlog/spdlog.h>

#include "tiki/common/clock.hpp"

namespace tiki {

namespace {

std::atomic<bool> g_shutdown{false};
std::mutex g_loops_mutex;
std::vector<dds_entity_t> g_guards;  // guard conditions of every live loop

void trigger_all_guards() {
  std::lock_guard lock(g_loops_mutex);
  for (auto g : g_guards) dds_set_guardcondition(g, true);
}

}  // namespace

void install_shutdown_signals() {
  static std::once_flag once;
  std::call_once(once, [] {
    sigset_t set;
    sigemptyset(&set);
    sigaddset(&set, SIGINT);
    sigaddset(&set, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &set, nullptr);
    std::thread([set] {
      int sig = 0;
      while (sigwait(&set, &sig) == 0) {
        spdlog::info("{} received, shutting down", sig == SIGINT ? "SIGINT" : "SIGTERM");
        g_shutdown = true;
        trigger_all_guards();
      }
    }).detach();
  });
}

bool shutdown_requested() { return g_shutdown; }

struct Loop::Impl {
  struct Timer {
    double period;  // 0: one-shot
    double next;
    std::function<void()> fn;
  };
  dds_entity_t waitset = 0;
  dds_entity_t guard = 0;
  struct Registered {
    dds_entity_t reader;
    dds_entity_t condition;  // a child of the reader: deleted (and detached) with it
    std::string topic;
  };
  std::vector<Registered> readers;
  std::vector<std::function<void()>> handlers;
  std::vector<Timer> timers;
  std::atomic<bool> stop{false};
  // Datagrams: receiver threads queue them and raise `datagram_guard`; the loop hands them out.
  struct Datagram {
    std::size_t socket;
    std::vector<std::uint8_t> bytes;
    sockaddr_in from;
  };
  dds_entity_t datagram_guard = 0;
  // A socket handed to on_datagram: the caller's descriptor, which file it named then, and the
  // loop's own duplicate that the receiver reads (open until the receivers stop).
  struct Socket {
    int fd;
    dev_t dev;
    ino_t ino;
    int own_fd;
    DatagramFn fn;
    bool still_open() const {
      struct stat st {};
      return fstat(fd, &st) == 0 && st.st_dev == dev && st.st_ino == ino;
    }
  };
  std::vector<Socket> sockets;
  std::vector<std::thread> receivers;
  std::mutex queue_mutex;
  std::vector<Datagram> queue;
  std::atomic<bool> receivers_stop{false};
  void deliver_datagrams() {
    std::vector<Datagram> batch;
    {
      std::lock_guard lock(queue_mutex);
      batch.swap(queue);
    }
    for (auto& d : batch) {
      const Socket& s = sockets[d.socket];
      if (!s.still_open()) {
        throw std::logic_error("Loop: the socket (fd " + std::to_string(s.fd) +
                               ") handed to on_datagram was closed while the loop runs; keep it "
                               "open until run() returns");
      }
      s.fn(d.bytes, d.from);
    }
  }
};

namespace {
constexpr dds_attach_t kShutdownGuard = -1;
constexpr dds_attach_t kDatagramGuard = -2;
constexpr std::size_t kMaxQueuedDatagrams = 4096;  // beyond this a stalled loop drops the oldest
}  // namespace

// The waitset and guards belong to the library, not to the participant, so one loop can wait on
// readers of several participants (a launcher or a test watching several domains).
Loop::Loop(dds::Participant&) : impl_(std::make_unique<Impl>()) {
  impl_->waitset = dds::check(dds_create_waitset(DDS_CYCLONEDDS_HANDLE), "create waitset");
  impl_->guard = dds::check(dds_create_guardcondition(DDS_CYCLONEDDS_HANDLE), "create guard");
  dds::check(dds_waitset_attach(impl_->waitset, impl_->guard, kShutdownGuard), "attach guard");
  impl_->datagram_guard = dds::check(dds_create_guardcondition(DDS_CYCLONEDDS_HANDLE), "guard");
  dds::check(dds_waitset_attach(impl_->waitset, impl_->datagram_guard, kDatagramGuard), "attach");
  std::lock_guard lock(g_loops_mutex);
  g_guards.push_back(impl_->guard);
}

Loop::~Loop() {
  stop_receivers();
  {
    std::lock_guard lock(g_loops_mutex);
    std::erase(g_guards, impl_->guard);
  }
  // A condition whose reader is gone went with it; its handle must not be deleted again (it may
  // name a new entity by now).
  for (const auto& r : impl_->readers) {
    if (dds_get_parent(r.condition) == r.reader) dds_delete(r.condition);
  }
  dds_delete(impl_->guard);
  dds_delete(impl_->datagram_guard);
  dds_delete(impl_->waitset);
}

void Loop::add_reader(dds_entity_t reader, const char* topic, std::function<void()> handler) {
  dds_entity_t cond = dds::check(dds_create_readcondition(reader, DDS_ANY_STATE), "read condition");
  const auto index = static_cast<dds_attach_t>(impl_->handlers.size());
  dds::check(dds_waitset_attach(impl_->waitset, cond, index), "attach reader");
  impl_->readers.push_back({reader, cond, topic});
  impl_->handlers.push_back(std::move(handler));
}

// A destroyed reader's condition leaves the waitset with it, so its handler is never called; but
// its data would silently stop flowing: say so.
void Loop::check_readers() const {
  for (const auto& r : impl_->readers) {
    if (dds_get_parent(r.condition) != r.reader) {
      throw std::logic_error("Loop: the reader of " + r.topic +
                             " handed to on_data was destroyed while the loop runs; keep it "
                             "until run() returns");
    }
  }
}

void Loop::on_datagram(int fd, DatagramFn fn) {
  struct stat st {};
  if (fstat(fd, &st) != 0) throw std::invalid_argument("Loop::on_datagram: fd is not open");
  const int own_fd = fcntl(fd, F_DUPFD_CLOEXEC, 0);
  if (own_fd < 0) throw std::runtime_error("Loop::on_datagram: cannot duplicate the socket");
  const std::size_t index = impl_->sockets.size();
  impl_->sockets.push_back({fd, st.st_dev, st.st_ino, own_fd, std::move(fn)});
  Impl* impl = impl_.get();
  impl_->receivers.emplace_back([impl, fd = own_fd, index] {
    std::vector<std::uint8_t> buf(65536);
    while (!impl->receivers_stop) {
      pollfd p{fd, POLLIN, 0};
      if (poll(&p, 1, 100) <= 0) continue;
      sockaddr_in from{};
      socklen_t len = sizeof from;
      const ssize_t n = recvfrom(fd, buf.data(), buf.size(), MSG_DONTWAIT,
                                 reinterpret_cast<sockaddr*>(&from), &len);
      if (n < 0) continue;
      {
        std::lock_guard lock(impl->queue_mutex);
        if (impl->queue.size() >= kMaxQueuedDatagrams) impl->queue.erase(impl->queue.begin());
        impl->queue.push_back({index, {buf.begin(), buf.begin() + n}, from});
      }
      dds_set_guardcondition(impl->datagram_guard, true);
    }
  });
}

void Loop::every(double period_s, std::function<void()> fn) {
  impl_->timers.push_back({period_s, steady_s() + period_s, std::move(fn)});
}

void Loop::after(double delay_s, std::function<void()> fn) {
  impl_->timers.push_back({0.0, steady_s() + delay_s, std::move(fn)});
}

void Loop::stop() {
  impl_->stop = true;
  dds_set_guardcondition(impl_->guard, true);
}

bool Loop::stopped() const { return impl_->stop || g_shutdown; }

void Loop::run() {
  run_for(-1.0);
  // The sockets may close once run() returns: stop reading them now.
  stop_receivers();
}

void Loop::stop_receivers() {
  impl_->receivers_stop = true;
  for (auto& t : impl_->receivers) t.join();
  impl_->receivers.clear();
  for (auto& s : impl_->sockets) {
    if (s.own_fd >= 0) close(s.own_fd);
    s.own_fd = -1;
  }
  std::lock_guard lock(impl_->queue_mutex);
  impl_->queue.clear();  // nothing of a socket no longer read is handed out later
}

bool Loop::run_until(const std::function<bool()>& done, double timeout_s) {
  const double end = steady_s() + timeout_s;
  while (!done() && !stopped() && steady_s() < end) run_for(std::min(0.01, end - steady_s()));
  return done();
}

void Loop::run_for(double duration_s) {
  const double end = duration_s >= 0 ? steady_s() + duration_s : 0.0;
  std::vector<dds_attach_t> fired(impl_->handlers.size() + 2);
  while (!stopped()) {
    double now = steady_s();
    if (duration_s >= 0 && now >= end) break;
    double wake = duration_s >= 0 ? end : now + 1.0;
    for (const auto& t : impl_->timers) wake = std::min(wake, t.next);
    const double wait = std::max(0.0, wake - now);
    fired.resize(impl_->handlers.size() + 2);  // + both guards
    dds_return_t n = dds_waitset_wait(impl_->waitset, fired.data(), fired.size(),
                                      static_cast<dds_duration_t>(wait * 1e9));
    check_readers();
    for (dds_return_t i = 0; i < n && !stopped(); ++i) {
      const dds_attach_t a = fired[static_cast<std::size_t>(i)];
      if (a >= 0) {
        const auto k = static_cast<std::size_t>(a);
        // An earlier handler of this batch may have destroyed it.
        if (dds_get_parent(impl_->readers[k].condition) != impl_->readers[k].reader) check_readers();
        impl_->handlers[k]();
      }
      if (a == kDatagramGuard) {
        bool raised = false;
        dds_take_guardcondition(impl_->datagram_guard, &raised);
        impl_->deliver_datagrams();
      }
    }
    bool taken = false;
    dds_take_guardcondition(impl_->guard, &taken);
    now = steady_s();
    // Timers may add timers: iterate by index over a snapshot of the count.
    const std::size_t count = impl_->timers.size();
    for (std::size_t i = 0; i < count && !stopped(); ++i) {
      if (impl_->timers[i].next > now) continue;
      auto fn = impl_->timers[i].fn;
      if (impl_->timers[i].period > 0) {
        auto& t = impl_->timers[i];
        t.next += t.period;
        if (t.next < now) t.next = now + t.period;
      } else {
        impl_->timers[i].next = -1;  // marks a one-shot as done
      }
      fn();
    }
    std::erase_if(impl_->timers, [](const Impl::Timer& t) { return t.next < 0; });
  }
}

}  // namespace tiki
