// A stop asked for by SIGINT or SIGTERM, noticed between units of work: `rasterpipe animate`
// finishes the frame in flight (written atomically, io/atomic_output.hpp), writes no more
// and exits with 128 + the signal's number (130 for SIGINT, 143 for SIGTERM), as shells
// report a process a signal stopped. A second signal while stopping kills at once (the
// default action is restored by the first).
//
// A minimal stand-in until the interrupt handling of the fuzzing work (io/interrupt.hpp:
// handlers that remove the temporary file in flight and exit at once) is on main.
// Implements: installing the handlers, reading the flag (async-signal-safe: a sig_atomic_t).
// Does not implement: removing temporary files, SIGHUP.
#pragma once

namespace rasterpipe {

// Installs handlers for SIGINT and SIGTERM that record the signal. A signal already ignored
// (nohup, a background job) stays ignored.
void installStopRequestHandlers();

// 0 while no stop was asked for; else the signal's number.
int stopRequested();

}  // namespace rasterpipe
