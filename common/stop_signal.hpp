// SIGINT and SIGTERM as a request to stop, for the executables' main loops: the handler only
// sets a flag, which the loops (and the inputs that wait) read.
#pragma once

#include <atomic>

namespace sgraphs {

// Installs the handlers of SIGINT and SIGTERM; call once, first thing in main.
void installStopSignals();
// Set once a stop signal arrived.
const std::atomic<bool>& stopRequested();

}  // namespace sgraphs
