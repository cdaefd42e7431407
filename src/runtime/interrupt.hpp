#pragma once
// Ctrl-C (SIGINT) and SIGTERM as a request to stop at the next safe point, not a kill. The program owning the
// process installs the handlers once; long work (training, rollouts, studies) is handed a stop-request callback
// and polls it between steps, so it stops with nothing half-written — a training run keeps its last
// checkpoint, an evaluation leaves no partial directory — and the program says what was kept and exits
// 128 + signal. A second signal while stopping takes the default action (the process ends at once).
//
// Signals are process-wide by nature: the one flag lives here, written only by the handler.
#include <stdexcept>
#include <string>

namespace etank::runtime {

void install_interrupt_handlers();
bool interrupt_requested();  // async-signal-safe read of the flag
int interrupt_signal();      // the signal that asked (0 if none)

// Thrown by work that cannot return a partial result when it sees the request (e.g. a rollout).
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& where) : std::runtime_error("interrupted " + where) {}
};

}  // namespace etank::runtime
