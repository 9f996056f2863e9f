#pragma once

#include "backbone/run_result.hpp"

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

// The one part-file scheme of the resumable runners (sweep_runner for grids, batch_runner for
// the batches of converge and scaling): a folder with one file per run that ended,
//   FOLDER/KEY.h5      the run file of a run that finished (io/run_record.hpp),
//   FOLDER/KEY.failed  the error of a run that threw,
// each written atomically, so a kill loses only the runs in flight and a resume runs exactly
// those. Only the key differs between the two runners, because what says "the same run"
// differs: a grid task is its index in the grid, and the folder's marker file `grid_hash` says
// which grid ("task-000047"); a batch of converge or scaling may gain runs on a resume, so its
// key is the run's name and a hash of its arguments ("fire-seed1-a9abeaf73ce8"), and a part
// is reused only by a task asking for exactly that run. These are the names both runners have
// always written, so parts folders of earlier versions resume as they are
// (tests/test_run_parts_resume_cli.cpp builds one of each by hand and resumes it).
namespace bijam {

// What a parts folder holds for one key.
struct FoundPart {
  enum class State { Missing, Finished, Failed };
  State state = State::Missing;
  std::string path;  // the run file, when Finished
  std::string error; // what the run said, when Failed
};

class RunParts {
public:
  explicit RunParts(std::string folder) : folder_(std::move(folder)) {}
  const std::string& folder() const { return folder_; }

  std::string finished_path(const std::string& key) const; // FOLDER/KEY.h5
  std::string failed_path(const std::string& key) const;   // FOLDER/KEY.failed
  // A finished part wins over a failure left beside it by an earlier try.
  FoundPart find(const std::string& key) const;

  // Makes the folder if it is absent.
  void create() const;
  // Removes what a kill in the middle of a part's write left behind (".tmp-" files: the run
  // they held is run again); nothing if the folder is absent.
  void remove_temporaries() const;
  // Writes the part of a finished run, atomically; returns its path.
  std::string record_finished(const std::string& key, const RunResult& result) const;
  void record_failed(const std::string& key, const std::string& error) const;

  // A small text file in the folder naming what its parts belong to (a sweep's grid_hash);
  // none if absent.
  std::optional<std::string> marker(const std::string& name) const;
  void write_marker(const std::string& name, const std::string& text) const;

private:
  std::string folder_;
};

// The key of grid task `task`: "task-000047".
std::string grid_task_key(std::size_t task);
// The key of a batch's run: NAME-<the first 12 hex digits of FNV-1a 64 of its arguments, each
// followed by a NUL>.
std::string batch_task_key(const std::string& name, const std::vector<std::string>& arguments);

// The whole file as it is; empty if it cannot be read.
std::string read_text(const std::string& path);

} // namespace bijam
