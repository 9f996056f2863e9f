#pragma once

// What the tests that drive the built `bijam` executable share: a scratch
// folder, running a command with its output captured, and reading it back.
#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdlib>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>
#include <vector>

namespace bijam::test {

namespace fs = std::filesystem;

// The names in a folder, sorted: what a command left there.
inline std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The rows of a .dat file that are not comments, split into numbers.
inline std::vector<std::vector<double>> dat_rows(const std::string& text) {
  std::vector<std::vector<double>> rows;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream ls(line);
    std::vector<double> row;
    for (std::string cell; ls >> cell;)
      row.push_back(cell == "NaN" ? std::nan("") : std::stod(cell));
    rows.push_back(row);
  }
  return rows;
}

inline std::size_t line_count(const std::string& s) {
  return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n'));
}

struct TempDir {
  fs::path path;
  explicit TempDir(const std::string& tag) {
    static int counter = 0;
    path = fs::temp_directory_path() / ("bijam_test_" + tag + "_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(counter++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  std::string file(const std::string& name) const { return (path / name).string(); }
};

// Writes text to p, replacing what was there.
inline void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary | std::ios::trunc) << text;
}

// The smallest sweep a diagram can be drawn from (two size ratios x two compositions of 64
// disks): seconds, also under the sanitizers.
inline constexpr const char* small_diagram_grid =
    "backend = \"fire\"\nN = 64\ndelta = [0.5, 0.7]\nxs = [0.3, 0.5]\n"
    "[options]\ncontact = \"harmonic\"\n";

// Writes small_diagram_grid to dir/small.toml and sweeps it into dir/NAME.
inline bool make_small_sweep(const fs::path& dir, const fs::path& capture, const std::string& name);

inline std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// What h5dump -A says of an HDF5 file: its datasets, and how many carry each of
// the `units` and `description` attributes (those of groups, e.g. a run parameter
// named units, not counted): the three agree when every dataset describes itself.
struct DescribedDatasets {
  std::size_t datasets = 0, units = 0, descriptions = 0;
};
inline DescribedDatasets described_datasets(const std::string& h5) {
  const std::string listing =
      fs::temp_directory_path() / ("bijam_h5dump_" + std::to_string(::getpid()));
  DescribedDatasets d;
  if (std::system(("h5dump -A '" + h5 + "' > '" + listing + "'").c_str()) != 0)
    return d;
  std::ifstream in(listing);
  std::string open; // the kind of each open block: D dataset, G group, A attribute, o other
  for (std::string line; std::getline(in, line);) {
    const bool in_dataset = !open.empty() && open.back() == 'D';
    if (line.find("DATASET \"") != std::string::npos)
      ++d.datasets;
    if (in_dataset && line.find("ATTRIBUTE \"units\"") != std::string::npos)
      ++d.units;
    if (in_dataset && line.find("ATTRIBUTE \"description\"") != std::string::npos)
      ++d.descriptions;
    const auto last = line.find_last_not_of(' ');
    if (last != std::string::npos && line[last] == '{')
      open += line.find("DATASET \"") != std::string::npos     ? 'D'
              : line.find("GROUP \"") != std::string::npos     ? 'G'
              : line.find("ATTRIBUTE \"") != std::string::npos ? 'A'
                                                               : 'o';
    else if (line.find_first_not_of(' ') != std::string::npos &&
             line[line.find_first_not_of(' ')] == '}' && !open.empty())
      open.pop_back();
  }
  fs::remove(listing);
  return d;
}

struct Outcome {
  int status = -1;
  std::string out, err;
};

// Runs `[env] bijam <args>` from `cwd` with stdout and stderr captured in
// `capture` (beside, not inside, cwd). The timeout keeps a bad input that is
// wrongly accepted from hanging the suite; `timeout` replaces it (e.g.
// "timeout -s TERM 2" to interrupt a command).
inline Outcome run_bijam(const std::string& args, const fs::path& cwd, const fs::path& capture,
                         const std::string& env = "", const std::string& timeout = "timeout 120") {
  // Named for cwd (a TempDir, unique to this test process): `capture` may be a
  // folder that tests running beside this one write into too.
  const std::string tag = cwd.filename().string();
  const fs::path out = capture / (tag + ".stdout"), err = capture / (tag + ".stderr");
  const std::string cmd = "cd '" + cwd.string() + "' && " + timeout + " " +
                          (env.empty() ? "" : "env " + env + " ") + "'" BIJAM_EXECUTABLE "' " +
                          args + " >'" + out.string() + "' 2>'" + err.string() + "' </dev/null";
  const int raw = std::system(cmd.c_str());
  Outcome o;
  o.status = WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
  o.out = slurp(out);
  o.err = slurp(err);
  std::error_code ec;
  fs::remove(out, ec);
  fs::remove(err, ec);
  return o;
}

inline bool make_small_sweep(const fs::path& dir, const fs::path& capture,
                             const std::string& name) {
  write(dir / "small.toml", small_diagram_grid);
  return run_bijam("sweep small.toml -o " + name + " --quiet --jobs 2", dir, capture).status == 0;
}

// Polls `ready` until it holds, for at most `limit`: a test that must act once bijam has
// reached some point waits for that point, not for a guess of how long it takes here.
template <class Ready>
bool wait_for(Ready&& ready, std::chrono::seconds limit = std::chrono::seconds(60)) {
  const auto deadline = std::chrono::steady_clock::now() + limit;
  while (!ready()) {
    if (std::chrono::steady_clock::now() >= deadline)
      return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

// How many files in dir end in `extension`; 0 while dir does not exist.
inline std::size_t count_files(const fs::path& dir, const std::string& extension) {
  std::size_t n = 0;
  std::error_code ec;
  // The error_code forms: bijam may create or remove dir while it is read.
  for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec))
    n += it->path().extension() == extension;
  return n;
}

// `bijam <args>` started from `cwd` without waiting for it, stdout discarded and stderr
// into `err`, for the tests that signal it mid-work. One a test leaves running (a failed
// REQUIRE) is killed and reaped, so no packing outlives its test.
class Background {
public:
  Background(const std::vector<std::string>& args, const fs::path& cwd, const fs::path& err) {
    // Built before fork: until exec the child may make only async-signal-safe calls.
    std::vector<std::string> argv_text{BIJAM_EXECUTABLE};
    argv_text.insert(argv_text.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (std::string& a : argv_text)
      argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string dir = cwd.string(), err_path = err.string();
    // Closed by the exec: until then the child is a copy of this test, with the test
    // runner's own signal handlers, which catches() would take for bijam's.
    int exec_done[2];
    if (::pipe2(exec_done, O_CLOEXEC) != 0)
      return;
    pid_ = ::fork();
    if (pid_ == 0) {
      const int null = ::open("/dev/null", O_RDWR);
      const int e = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      if (null < 0 || e < 0 || ::chdir(dir.c_str()) != 0 || ::dup2(null, 0) < 0 ||
          ::dup2(null, 1) < 0 || ::dup2(e, 2) < 0)
        ::_exit(127);
      ::execv(argv[0], argv.data());
      ::_exit(127);
    }
    ::close(exec_done[1]);
    char c;
    while (pid_ > 0 && ::read(exec_done[0], &c, 1) < 0 && errno == EINTR) {
    }
    ::close(exec_done[0]);
  }
  ~Background() {
    if (running()) {
      ::kill(pid_, SIGKILL);
      wait();
    }
  }
  Background(const Background&) = delete;
  Background& operator=(const Background&) = delete;

  // Reaps it if it has ended.
  bool running() {
    if (pid_ <= 0)
      return false;
    if (!ended_ && ::waitpid(pid_, &status_, WNOHANG) == pid_)
      ended_ = true;
    return !ended_;
  }
  // Whether it has set a handler for sig (SigCgt in /proc/PID/status).
  bool catches(int sig) const {
    std::ifstream in("/proc/" + std::to_string(pid_) + "/status");
    for (std::string line; std::getline(in, line);)
      if (line.rfind("SigCgt:", 0) == 0)
        return (std::stoull(line.substr(7), nullptr, 16) >> (sig - 1)) & 1u;
    return false;
  }
  void signal(int sig) const {
    if (pid_ > 0) // kill(-1, ...) would signal every process this user may
      ::kill(pid_, sig);
  }
  // The raw wait status.
  int wait() {
    if (pid_ > 0 && !ended_ && ::waitpid(pid_, &status_, 0) == pid_)
      ended_ = true;
    return status_;
  }

private:
  pid_t pid_ = -1;
  int status_ = 0;
  bool ended_ = false;
};

inline std::size_t lines(const std::string& s) {
  std::size_t n = 0;
  for (char c : s)
    n += c == '\n';
  return n;
}

// The table's rows as CSV, each without its wall_s cell (the one that differs between runs);
// a table that cannot be made is one row saying so, which no comparison passes.
inline std::vector<std::string> rows_without_timing(const TempDir& dir, const TempDir& cap,
                                                    const std::string& file) {
  const Outcome t = run_bijam("table " + file + " --csv", dir.path, cap.path);
  if (t.status != 0)
    return {"bijam table " + file + " failed: " + t.err};
  std::istringstream in(t.out);
  std::vector<std::string> rows;
  std::size_t wall = std::string::npos;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::istringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');)
      cells.push_back(c);
    if (wall == std::string::npos)
      for (std::size_t k = 0; k < cells.size(); ++k)
        if (cells[k] == "wall_s")
          wall = k;
    std::string row;
    for (std::size_t k = 0; k < cells.size(); ++k)
      if (k != wall)
        row += cells[k] + ',';
    rows.push_back(row);
  }
  return rows;
}

} // namespace bijam::test
