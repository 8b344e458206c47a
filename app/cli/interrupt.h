#pragma once
// Ctrl-C (SIGINT) and SIGTERM during a verb. The first asks the work to stop at its next frame,
// round or step: the verb then closes what it was writing (a session marked aborted, with a
// session_end or protocol_end event saying why; a calibration writes nothing) and exits with
// 128 + the signal's number, as a shell reports a process the signal ended. The first signal
// also says so on stderr; a second ends the process at once. Installed by the verbs that have
// a step to stop at (sim, demo, run, calibrate, track, evaluate).
#include <string>

namespace gazelab::cli {

void installInterruptHandlers();
bool interrupted();
// "interrupted by SIGINT (Ctrl-C)", or "" when no signal came.
std::string interruptReason();
// 128 + the signal's number (130 for SIGINT, 143 for SIGTERM), or `otherwise` when none came.
int exitStatusAfterInterrupt(int otherwise);

}  // namespace gazelab::cli
