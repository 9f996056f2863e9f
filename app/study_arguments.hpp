#pragma once

#include <cstdint>
#include <string>
#include <vector>

// What the study commands (converge, scaling) parse alike.
namespace bijam::app {

// "1,4, 7" -> {"1", "4", "7"} (spaces dropped, empty items kept for the caller to refuse).
std::vector<std::string> split_list(const std::string& text, char sep);

// "1-3", "1,4,7-9": every seed once, in the order given; throws InputError naming the
// option (e.g. "--seeds") for anything else.
std::vector<std::uint64_t> parse_seeds(const std::string& text);

// OUT.h5 -> OUT; OUT -> OUT.report.
std::string default_report_folder(const std::string& output);

// 75 s -> "1m15s", 4.2 s -> "4.2s".
std::string duration_text(double seconds);

} // namespace bijam::app
