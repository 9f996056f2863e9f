#pragma once

#include "backbone/run_result.hpp"
#include "backbone/state.hpp"

#include <CLI/CLI.hpp>

#include <string>

// Where the commands that read one stored state (export, render, analyse) find it.
namespace bijam::app {

// The state `name` (J1 or J2) of a run read from `path`; throws InputError naming
// the states the run holds when it lacks that one.
const FullState& stored_state(const RunResult& run, const std::string& name,
                              const std::string& path);

// The run a command reads: a run file, or with `task` (--task K) the run of task K
// stored inside a sweep file. Throws InputError for a sweep without a task (naming
// --task) and for a task the sweep did not store.
RunResult read_run_input(const std::string& path, const CLI::Option* task_opt, std::size_t task);

// Adds --task K with the one help text export and render share.
CLI::Option* add_task_option(CLI::App& command, std::size_t& task);

struct NamedState {
  std::string name;    // J1, J2 (a run) or input, minimised (bijam analyse -o)
  std::string contact; // the contact law the state was made or analysed with
  std::string rule;    // the backbone rule of its classes ("" if unrecorded)
  FullState state;
};

// A state of a run file, a sweep's task or an analysis file. An empty name is J1
// of a run and the last state of an analysis file (the minimised one if present).
// Throws InputError naming the states the file holds when it lacks that one.
NamedState read_named_state(const std::string& path, const std::string& name,
                            const CLI::Option* task_opt, std::size_t task);

} // namespace bijam::app
