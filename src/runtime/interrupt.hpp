#pragma once
// Ctrl-C (SIGINT) and SIGTERM as a request to stop at the next safe point, not a kill. The program owning the
// process installs the handlers once; long work (training, rollouts, studies) is handed a stop-request callback
// and polls it between steps, so it stops with nothing half-written — a training run keeps its last
// checkpoint, an evaluation leaves no partial directory — and the program says what was kept and exits
// 128 + signal.
//
// Signals that arrive together are one request: a terminal's Ctrl-C reaches the whole process group, `timeout`
// signals its child and then its group, Slurm signals every process of a job, and a parent (a study) forwards
// its request to its children; those copies land within milliseconds. Only a signal more than
// kRepeatedStopSignalWindowMs after the first is taken as a deliberate second request and ends the process
// at once (the default action of that signal).
//
// Signals are process-wide by nature: the request and its time live here, written only by the handler.
#include <cstdint>
#include <stdexcept>
#include <string>

namespace etank::runtime {

inline constexpr std::int64_t kRepeatedStopSignalWindowMs = 1000;

void install_interrupt_handlers();
bool interrupt_requested();  // async-signal-safe read of the flag
int interrupt_signal();      // the signal that asked (0 if none)

// What the handler does with a stop signal, given when the first one arrived (a negative time: none yet).
enum class StopSignalAction { request_stop, same_request, end_now };
StopSignalAction stop_signal_action(std::int64_t first_signal_ms, std::int64_t now_ms);

// Thrown by work that cannot return a partial result when it sees the request (e.g. a rollout).
class Interrupted : public std::runtime_error {
 public:
  explicit Interrupted(const std::string& where) : std::runtime_error("interrupted " + where) {}
};

}  // namespace etank::runtime
