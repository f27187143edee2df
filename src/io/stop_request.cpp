#include <rasterpipe/io/stop_request.hpp>

#include <csignal>
#include <initializer_list>

namespace rasterpipe {

namespace {

volatile std::sig_atomic_t gStopSignal = 0;

extern "C" void recordStop(int signal) {
    gStopSignal = signal;
    std::signal(signal, SIG_DFL);  // a second Ctrl-C stops at once
}

}  // namespace

void installStopRequestHandlers() {
    for (int signal : {SIGINT, SIGTERM}) {
        struct sigaction current {};
        sigaction(signal, nullptr, &current);
        if (current.sa_handler == SIG_IGN) continue;
        struct sigaction action {};
        action.sa_handler = recordStop;
        sigemptyset(&action.sa_mask);
        sigaction(signal, &action, nullptr);
    }
}

int stopRequested() { return gStopSignal; }

}  // namespace rasterpipe
