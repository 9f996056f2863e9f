#include "figures/report_folder.hpp"

#include "io/atomic_file.hpp"
#include "packing/error.hpp"

#include <algorithm>
#include <cerrno>
#include <csignal>
#include <fmt/format.h>
#include <fstream>
#include <stdexcept>
#include <sys/stat.h>
#include <unistd.h>
#include <vector>

namespace bijam {

namespace fs = std::filesystem;

namespace {

bool starts_with_marker(const fs::path& dir, const std::string& marker) {
  std::ifstream in(dir / "report.md");
  std::string line;
  return in && std::getline(in, line) && line == marker;
}

// What a report writes: its Markdown, pictures (in any --format), gnuplot scripts and data
// files, no folders.
bool report_kind_of_file(const fs::directory_entry& e) {
  std::error_code ec;
  if (!e.is_regular_file(ec) || e.is_symlink(ec))
    return false;
  const std::string ext = e.path().extension().string();
  return ext == ".md" || ext == ".png" || ext == ".pdf" || ext == ".svg" || ext == ".gp" ||
         ext == ".dat";
}

} // namespace

std::vector<std::string> foreign_files(const fs::path& dir) {
  std::vector<std::string> out;
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(dir, ec))
    if (!report_kind_of_file(e))
      out.push_back(e.path().filename().string());
  std::sort(out.begin(), out.end());
  return out;
}

void refuse_foreign_files(const fs::path& dir, const std::string& output) {
  const std::vector<std::string> foreign = foreign_files(dir);
  if (foreign.empty())
    return;
  std::string list;
  for (std::size_t k = 0; k < foreign.size() && k < 3; ++k)
    list += (k ? ", " : "") + foreign[k];
  if (foreign.size() > 3)
    list += fmt::format(" and {} more", foreign.size() - 3);
  throw InputError(fmt::format("{} holds files a report does not write ({}): replacing the report "
                               "would delete them; move them away or choose another folder",
                               output, list));
}

fs::path check_report_folder(const std::string& output, const std::string& marker, bool force) {
  if (output.empty())
    throw InputError("the report folder's path is empty");
  fs::path target = fs::absolute(output).lexically_normal();
  if (target.filename().empty())
    target = target.parent_path();
  std::error_code ec;
  if (fs::exists(target, ec)) {
    if (!fs::is_directory(target, ec))
      throw InputError(fmt::format("{} exists and is not a folder", output));
    if (!fs::is_empty(target, ec) && !starts_with_marker(target, marker) && !force)
      throw InputError(fmt::format("{} exists and is not a report of this kind; it is replaced "
                                   "only with --force (and only if it holds nothing but a "
                                   "report); or choose another folder",
                                   output));
    refuse_foreign_files(target, output);
  }
  // One rule for every output: its folder must exist (a typo in a path never makes a tree of
  // folders), as for the files bijam writes.
  fs::path parent = target.parent_path();
  if (!parent.empty() && !fs::exists(parent, ec))
    throw InputError(fmt::format("cannot write the report folder {}: folder {} does not exist; "
                                 "make it first",
                                 output, parent.string()));
  // access(W_OK) says yes to root for /proc, where nothing can be made: probe by
  // making (and removing) a hidden folder, as publishing will.
  const fs::path probe = parent / fmt::format(".bijam-probe-{}", ::getpid());
  if (parent.empty() || !fs::is_directory(parent, ec) || ::mkdir(probe.c_str(), 0700) != 0)
    throw InputError(fmt::format("cannot write the report folder {}: {} is not a writable folder",
                                 output,
                                 parent.empty() ? std::string("its parent") : parent.string()));
  ::rmdir(probe.c_str());
  return target;
}

namespace {

// The PID a ".NAME.tmp-PID" or ".NAME.old-PID" entry ends with, 0 if none.
long pid_suffix(const std::string& entry, const std::string& prefix) {
  if (entry.rfind(prefix, 0) != 0)
    return 0;
  const std::string digits = entry.substr(prefix.size());
  if (digits.empty() || digits.find_first_not_of("0123456789") != std::string::npos)
    return 0;
  return std::stol(digits);
}

bool process_alive(long pid) {
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

// What a report writer killed mid-publish left beside target: its half-built temporary (which
// goes) and, killed between its two renames, the previous report moved aside (which comes back
// when target is missing, and goes otherwise).
void clean_stale_publishes(const fs::path& target) {
  const std::string name = target.filename().string();
  std::error_code ec;
  for (const fs::directory_entry& e : fs::directory_iterator(target.parent_path(), ec)) {
    const std::string entry = e.path().filename().string();
    if (const long pid = pid_suffix(entry, "." + name + ".tmp-"); pid > 0 && !process_alive(pid))
      fs::remove_all(e.path(), ec);
    else if (const long old = pid_suffix(entry, "." + name + ".old-");
             old > 0 && !process_alive(old)) {
      if (!fs::exists(target, ec))
        fs::rename(e.path(), target, ec);
      else
        fs::remove_all(e.path(), ec);
    }
  }
}

} // namespace

void publish_report_folder(const fs::path& target,
                           const std::function<void(const fs::path& temp)>& build) {
  clean_stale_publishes(target);
  std::vector<fs::path> made;
  for (fs::path p = target.parent_path(); !p.empty() && !fs::exists(p); p = p.parent_path())
    made.push_back(p);
  const std::string name = target.filename().string();
  const fs::path temp = target.parent_path() / fmt::format(".{}.tmp-{}", name, ::getpid());
  const fs::path old = target.parent_path() / fmt::format(".{}.old-{}", name, ::getpid());
  std::error_code ec;
  try {
    fs::create_directories(temp);
    build(temp);
    if (fs::exists(target)) {
      fs::rename(target, old);
      fs::rename(temp, target);
      fs::remove_all(old, ec);
    } else {
      fs::rename(temp, target);
    }
  } catch (...) {
    fs::remove_all(temp, ec);
    if (fs::exists(old, ec) && !fs::exists(target, ec))
      fs::rename(old, target, ec);
    for (const fs::path& p : made)
      fs::remove(p, ec);
    try {
      throw;
    } catch (const fs::filesystem_error& e) {
      // The folder the user named, not the hidden temporary the library tripped on.
      throw WriteError(fmt::format("cannot write the report folder '{}': {}", target.string(),
                                   e.code().message()));
    }
  }
}

void write_report_file(const fs::path& path, const std::string& text) {
  // Synced like every other output, so the folder's rename publishes data on disk.
  write_text_atomically(path.string(), text);
}

} // namespace bijam
