#include "runtime/interrupt.hpp"

#include <signal.h>
#include <time.h>
#include <unistd.h>

#include <atomic>
#include <csignal>

namespace etank::runtime {
namespace {

// Lock-free atomics rather than volatile sig_atomic_t: a process-directed signal runs its handler on any
// thread (torch and BLAS have their own), so two copies of one request may be handled at the same instant on
// two threads; each must see the other's time before its flag.
static_assert(std::atomic<int>::is_always_lock_free && std::atomic<std::int64_t>::is_always_lock_free,
              "signal handlers may only touch lock-free atomics");
std::atomic<std::int64_t> first_signal_ms{-1};
std::atomic<int> requested_signal{0};

std::int64_t monotonic_ms() {  // clock_gettime is async-signal-safe
  timespec now{};
  ::clock_gettime(CLOCK_MONOTONIC, &now);
  return static_cast<std::int64_t>(now.tv_sec) * 1000 + now.tv_nsec / 1000000;
}

void say(const char* text) {  // write(2) is async-signal-safe, stdio is not
  std::size_t length = 0;
  while (text[length] != '\0') ++length;
  [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, text, length);
}

extern "C" void on_stop_signal(int signal) {
  const std::int64_t now = monotonic_ms();
  std::int64_t first = -1;
  switch (stop_signal_action(first_signal_ms.load(), now)) {
    case StopSignalAction::request_stop:
      // The first to arrive sets the time; a copy handled at the same instant on another thread keeps it.
      first_signal_ms.compare_exchange_strong(first, now);
      requested_signal.store(signal);
      return;
    case StopSignalAction::same_request:
      return;
    case StopSignalAction::end_now:
      say("etank: second stop signal: ending at once\n");
      std::signal(signal, SIG_DFL);
      ::raise(signal);
      return;
  }
}

void install(int signal) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  sigaddset(&action.sa_mask, SIGINT);  // one handler at a time on a thread
  sigaddset(&action.sa_mask, SIGTERM);
  action.sa_flags = SA_RESTART;  // waits and reads in progress carry on: only the polls see the request
  sigaction(signal, &action, nullptr);
}

}  // namespace

StopSignalAction stop_signal_action(std::int64_t first_ms, std::int64_t now_ms) {
  if (first_ms < 0) return StopSignalAction::request_stop;
  return now_ms - first_ms > kRepeatedStopSignalWindowMs ? StopSignalAction::end_now : StopSignalAction::same_request;
}

void install_interrupt_handlers() {
  install(SIGINT);
  install(SIGTERM);
}

bool interrupt_requested() { return requested_signal.load() != 0; }
int interrupt_signal() { return requested_signal.load(); }

}  // namespace etank::runtime
