#include "app/study_arguments.hpp"

#include "figures/render.hpp"
#include "figures/report_folder.hpp"
#include "packing/error.hpp"

#include <charconv>
#include <filesystem>
#include <fmt/format.h>
#include <iostream>
#include <set>

namespace bijam::app {

namespace {

[[noreturn]] void bad(const std::string& what) {
  throw InputError(what);
}

std::uint64_t whole_number(const std::string& s, const std::string& list) {
  std::uint64_t v = 0;
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(s.data(), end, v);
  if (s.empty() || ec != std::errc() || ptr != end)
    bad(fmt::format("--seeds '{}': '{}' is not a whole number from 0 to 2^64 - 1; give seeds "
                    "as a list of numbers and ranges, e.g. 1-3 or 1,4,7-9",
                    list, s));
  return v;
}

} // namespace

std::vector<std::string> split_list(const std::string& text, char sep) {
  std::vector<std::string> out;
  std::string item;
  for (char c : text) {
    if (c == sep) {
      out.push_back(item);
      item.clear();
    } else if (c != ' ') {
      item += c;
    }
  }
  out.push_back(item);
  return out;
}

// "1-3", "1,4,7-9": every seed once, in the order given.
std::vector<std::uint64_t> parse_seeds(const std::string& text) {
  constexpr std::uint64_t most = 10000;
  std::vector<std::uint64_t> seeds;
  std::set<std::uint64_t> seen;
  for (const std::string& item : split_list(text, ',')) {
    if (item.empty())
      bad(fmt::format("--seeds '{}' has an empty item; give e.g. 1-3 or 1,4,7-9", text));
    const auto dash = item.find('-');
    const std::uint64_t lo = whole_number(item.substr(0, dash), text);
    const std::uint64_t hi =
        dash == std::string::npos ? lo : whole_number(item.substr(dash + 1), text);
    if (hi < lo)
      bad(fmt::format("--seeds '{}': the range {} runs backwards; write it {}-{}", text, item, hi,
                      lo));
    if (hi - lo >= most || seeds.size() + (hi - lo) >= most)
      bad(fmt::format("--seeds '{}' asks for more than {} seeds", text, most));
    for (std::uint64_t s = lo;; ++s) {
      if (!seen.insert(s).second)
        bad(fmt::format("--seeds '{}' names seed {} twice", text, s));
      seeds.push_back(s);
      if (s == hi)
        break;
    }
  }
  return seeds;
}

std::string default_report_folder(const std::string& output) {
  std::filesystem::path p(output);
  if (p.has_extension())
    return p.replace_extension().string();
  return output + ".report";
}

std::string duration_text(double s) {
  const auto t = static_cast<long>(s + 0.5);
  return t >= 60 ? fmt::format("{}m{:02d}s", t / 60, t % 60) : fmt::format("{:.1f}s", s);
}

std::filesystem::path check_study_folders(const std::string& output, const std::string& parts,
                                          bool resume, const std::string& report_option,
                                          const std::string& marker) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::exists(output, ec) && !resume)
    throw InputError(fmt::format("{} already exists: pass --resume to reuse its finished runs (in "
                                 "{}) and replace it, or choose another output",
                                 output, parts));
  if (fs::exists(parts, ec)) {
    if (!fs::is_directory(parts, ec))
      throw InputError(fmt::format("{} exists and is not a folder", parts));
    if (!resume)
      throw InputError(fmt::format("{} holds the runs of an earlier study: pass --resume to reuse "
                                   "them, or remove it",
                                   parts));
  }
  const std::string report = report_option.empty() ? default_report_folder(output) : report_option;
  const fs::path folder = check_report_folder(report, marker);
  if (folder == fs::absolute(parts).lexically_normal())
    throw InputError(
        fmt::format("the report folder {} is the parts folder; choose another --report", report));
  if (folder == fs::absolute(output).lexically_normal())
    throw InputError(fmt::format(
        "the report folder {} is the study's own output file; choose another --report", report));
  if (find_gnuplot().empty())
    throw InputError("gnuplot is not installed (not found on PATH); the report's figures need it "
                     "(Debian: apt-get install gnuplot-nox)");
  return folder;
}

void print_study_result(bool json, const std::string& output, const std::filesystem::path& report,
                        const StudyCounts& counts, const BatchOutcome& outcome,
                        const nlohmann::json& lines, const std::vector<std::string>& table,
                        const nlohmann::json& extra) {
  if (json) {
    nlohmann::json j{{"output", output},
                     {"report", report.string()},
                     {"runs", counts.runs},
                     {"already_done", outcome.already_done},
                     {"ran", outcome.ran},
                     {"failed", counts.failed},
                     {"unconverged", counts.unconverged},
                     {"notes", counts.notes},
                     {"lines", lines}};
    if (extra.is_object())
      j.update(extra);
    std::cout << j.dump() << '\n';
    return;
  }
  std::cout << fmt::format("{}: {} runs ({} already done, {} run now, {} failed, {} not "
                           "converged) in {}; report in {}\n",
                           output, counts.runs, outcome.already_done, outcome.ran, counts.failed,
                           counts.unconverged, duration_text(outcome.wall_seconds),
                           report.string());
  for (const std::string& line : table)
    std::cout << line << '\n';
}

} // namespace bijam::app
