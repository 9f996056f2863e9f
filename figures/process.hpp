#pragma once

#include <string>
#include <vector>

// The one way bijam runs another program (gnuplot, for every figure): fork and
// exec without a shell, so paths with spaces or quotes need no quoting, in a
// given folder, stdin on /dev/null, stdout and stderr collected together.
namespace bijam {

struct ProcessRun {
  bool started = false; // false: the program could not be executed at all
  int status = -1;      // exit status, -1 when it did not exit normally
  std::string output;   // what it wrote to stdout and stderr
};

// argv[0] is looked up on PATH unless it holds a '/'. Throws std::runtime_error
// only when the process cannot be created (pipe or fork failing).
ProcessRun run_process(const std::vector<std::string>& argv, const std::string& folder);

// The last non-blank line, and the first n non-blank lines joined by " | ":
// what a message quotes of a program's output.
std::string last_line(const std::string& text);
std::string first_lines(const std::string& text, std::size_t n);

} // namespace bijam
