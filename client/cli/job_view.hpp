#pragma once
// How jobs and their events read on a terminal, and how a watch keeps its stream: shared by
// `submit --wait` and `watch`.
#include <string>

#include "connection.hpp"

namespace landslide::cli {

const char* state_label(v1::JobState s);
// One line per job for `list`, and the block `status` prints.
std::string job_line(const v1::Job& job);
std::string job_block(const v1::Job& job);

// Follows the job's events to its end, resuming after UNAVAILABLE or an unrequested
// CANCELLED with a bounded backoff. A progress bar on stderr when it is a terminal (and not
// --json / --quiet); JSON Lines of events on stdout with --json. Returns the exit code
// from the job's end state (0 SUCCEEDED, 1 FAILED or CANCELLED).
int watch_job(Connection& conn, const GlobalOptions& global, const std::string& job_id, bool quiet);

}  // namespace landslide::cli
