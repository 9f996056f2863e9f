#pragma once

#include <string>

// Helpers shared by the two runners that keep one part file per finished run
// (sweep_runner for grids, batch_runner for other batches), so that both read
// back and report their parts in exactly the same way; they write them with
// write_text_atomically (io/atomic_file.hpp), whose ".tmp-<pid>" leftovers of a
// kill mid-write they remove.
namespace bijam {

// The whole file as it is; empty if it cannot be read.
std::string read_text(const std::string& path);

// A progress-line duration such as "42s", "3m07s" or "2h05m"; "?" when unknown
// (negative, NaN or absurdly large, as an ETA before any run has finished).
std::string progress_duration(double seconds);

} // namespace bijam
