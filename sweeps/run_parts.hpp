#pragma once

#include <string>

// Helpers shared by the two runners that keep one part file per finished run
// (sweep_runner for grids, batch_runner for other batches), so that both write,
// read back and report their parts in exactly the same way.
namespace bijam {

// Writes `text` to a temporary beside `path` and renames it over `path`, so a kill
// mid-write leaves a ".tmp-<pid>" leftover (which the runners remove) rather than a
// truncated part that would be taken for a finished run.
void write_text_atomically(const std::string& path, const std::string& text);

// The whole file as it is; empty if it cannot be read.
std::string read_text(const std::string& path);

// A progress-line duration such as "42s", "3m07s" or "2h05m"; "?" when unknown
// (negative, NaN or absurdly large, as an ETA before any run has finished).
std::string progress_duration(double seconds);

} // namespace bijam
