#include "runtime/interrupt.hpp"

#include <signal.h>

#include <csignal>

namespace etank::runtime {
namespace {

volatile std::sig_atomic_t requested_signal = 0;

extern "C" void on_stop_signal(int signal) {
  requested_signal = signal;
  std::signal(signal, SIG_DFL);  // a second Ctrl-C ends the process at once
}

void install(int signal) {
  struct sigaction action {};
  action.sa_handler = on_stop_signal;
  sigemptyset(&action.sa_mask);
  action.sa_flags = SA_RESTART;  // waits and reads in progress carry on: only the polls see the request
  sigaction(signal, &action, nullptr);
}

}  // namespace

void install_interrupt_handlers() {
  install(SIGINT);
  install(SIGTERM);
}

bool interrupt_requested() { return requested_signal != 0; }
int interrupt_signal() { return requested_signal; }

}  // namespace etank::runtime
