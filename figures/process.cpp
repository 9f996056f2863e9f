#include "figures/process.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <fmt/format.h>
#include <sstream>
#include <stdexcept>
#include <sys/wait.h>
#include <unistd.h>

namespace bijam {

ProcessRun run_process(const std::vector<std::string>& argv, const std::string& folder) {
  if (argv.empty())
    throw std::runtime_error("run_process: no program given");
  std::vector<char*> args;
  for (const auto& a : argv)
    args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // out carries the program's output; ready only reports a failed exec (it is
  // closed on exec, so a successful start reads as end of file).
  int out[2], ready[2];
  if (::pipe(out) != 0)
    throw std::runtime_error(fmt::format("cannot run {}: {}", argv[0], std::strerror(errno)));
  if (::pipe(ready) != 0) {
    ::close(out[0]);
    ::close(out[1]);
    throw std::runtime_error(fmt::format("cannot run {}: {}", argv[0], std::strerror(errno)));
  }
  ::fcntl(ready[1], F_SETFD, FD_CLOEXEC);
  const pid_t pid = ::fork();
  if (pid < 0) {
    for (int fd : {out[0], out[1], ready[0], ready[1]})
      ::close(fd);
    throw std::runtime_error(fmt::format("cannot run {}: {}", argv[0], std::strerror(errno)));
  }
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    ::close(out[0]);
    ::close(ready[0]);
    const int null = ::open("/dev/null", O_RDONLY);
    if (null >= 0)
      ::dup2(null, 0);
    ::dup2(out[1], 1);
    ::dup2(out[1], 2);
    ::close(out[1]);
    if (::chdir(folder.c_str()) == 0)
      ::execvp(args[0], args.data());
    const char failed = 1;
    [[maybe_unused]] const auto n = ::write(ready[1], &failed, 1);
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(ready[1]);
  ProcessRun r;
  std::array<char, 4096> buf;
  ssize_t got;
  while ((got = ::read(out[0], buf.data(), buf.size())) != 0) {
    if (got < 0) {
      if (errno == EINTR)
        continue;
      break;
    }
    r.output.append(buf.data(), static_cast<std::size_t>(got));
  }
  ::close(out[0]);
  char byte = 0;
  ssize_t failed;
  while ((failed = ::read(ready[0], &byte, 1)) < 0 && errno == EINTR) {
  }
  ::close(ready[0]);
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  r.started = failed != 1;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

std::string last_line(const std::string& text) {
  std::string s = text;
  while (!s.empty() && (s.back() == '\n' || s.back() == '\r' || s.back() == ' '))
    s.pop_back();
  const std::size_t nl = s.find_last_of('\n');
  return nl == std::string::npos ? s : s.substr(nl + 1);
}

std::string first_lines(const std::string& text, std::size_t n) {
  std::stringstream in(text);
  std::string line, out;
  while (n > 0 && std::getline(in, line)) {
    if (line.find_first_not_of(" \t") == std::string::npos)
      continue;
    out += (out.empty() ? "" : " | ") + line;
    --n;
  }
  return out;
}

} // namespace bijam
