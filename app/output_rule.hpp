#pragma once

#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace bijam::app {

// What a command writes, for the one overwrite rule every command follows.
enum class OutputKind {
  Run,           // bijam run -o
  Sweep,         // bijam sweep -o, bijam merge
  Convergence,   // bijam converge -o
  Scaling,       // bijam scaling -o
  Configuration, // bijam export -o (extended XYZ, LAMMPS dump or data)
  Picture,       // bijam render -o (NAME.png with NAME.dat and NAME.gp)
  Analysis,      // bijam analyse -o
};

// The overwrite rule: an output is never one of the command's inputs; an existing
// file is replaced only when it is a bijam file of the same kind (or with --force);
// and it must be creatable. Throws InputError (one line) otherwise, so a command
// calls this before any long work and never destroys a file it did not write.
void check_output(const std::string& output, OutputKind kind,
                  const std::vector<std::string>& inputs, bool force);

// Whether `path` is a file bijam writes as `kind` (false for a missing or
// unreadable file).
bool is_bijam_output(const std::string& path, OutputKind kind);

// Adds --force with the one help text every command shares.
void add_force_flag(CLI::App& command, bool& force);

} // namespace bijam::app
