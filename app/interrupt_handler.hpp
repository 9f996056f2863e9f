#pragma once

#include <cstddef>

namespace bijam::app {

// Installs `handler` for SIGINT and SIGTERM, except where the signal was ignored at
// start (nohup, a background job of a script): that choice of the caller stays.
void on_interrupt(void (*handler)(int));

// For a resumable batch (a sweep, converge, scaling): installs, as on_interrupt does, a handler
// that ends the process with 128 + the signal after one line on stderr,
//   bijam: interrupted (SIGINT): K of N <counted> done; rerun with --resume to run the rest
// ("terminated (SIGTERM)" for SIGTERM), K and N the last counts given to
// count_for_interrupt. `counted` ("packings", "runs") must outlive the process.
void report_counts_on_interrupt(const char* counted);
// The ended and total task counts the handler reports (a BatchOptions::on_count).
void count_for_interrupt(std::size_t done, std::size_t total);

} // namespace bijam::app
