#pragma once

// What the tests that run `bijam`'s dispatcher inside the test process share: the command
// line run through app/command_line.hpp, with what it prints on stdout and stderr captured.
#include "app/builtin_commands.hpp"
#include "app/command_line.hpp"

#include <cstdio>
#include <fcntl.h>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <span>
#include <sstream>
#include <string>
#include <unistd.h>
#include <vector>

namespace bijam::test {

struct InProcess {
  int status = -1;
  std::string out, err;
};

// "a b c" as {"a", "b", "c"}: a command line of words without quoting.
inline std::vector<std::string> words(const std::string& line) {
  std::vector<std::string> out;
  std::istringstream in(line);
  for (std::string w; in >> w;)
    out.push_back(w);
  return out;
}

// Runs `bijam <args>` with `commands` (the built-in ones unless given): std::cout is captured
// through its buffer, stderr (where failures go, by fprintf) through its descriptor.
inline InProcess
run_in_process(const std::vector<std::string>& args,
               std::span<const app::CommandFactory> commands = app::builtin_commands) {
  std::vector<const char*> argv{"bijam"};
  for (const std::string& a : args)
    argv.push_back(a.c_str());
  argv.push_back(nullptr);
  const std::filesystem::path err_file = std::filesystem::temp_directory_path() /
                                         ("bijam_in_process_stderr_" + std::to_string(::getpid()));

  std::ostringstream out;
  std::streambuf* const cout_buffer = std::cout.rdbuf(out.rdbuf());
  std::fflush(stderr);
  const int saved_stderr = ::dup(STDERR_FILENO);
  const int err_fd = ::open(err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  ::dup2(err_fd, STDERR_FILENO);
  ::close(err_fd);
  InProcess r;
  try {
    r.status = app::run_command_line(static_cast<int>(args.size() + 1), argv.data(), commands);
  } catch (...) {
    r.status = -2; // the dispatcher lets nothing escape: a test that sees this fails
  }
  std::fflush(stderr);
  ::dup2(saved_stderr, STDERR_FILENO);
  ::close(saved_stderr);
  std::cout.rdbuf(cout_buffer);

  r.out = out.str();
  std::ifstream in(err_file, std::ios::binary);
  std::stringstream err;
  err << in.rdbuf();
  r.err = err.str();
  std::filesystem::remove(err_file);
  return r;
}

} // namespace bijam::test
