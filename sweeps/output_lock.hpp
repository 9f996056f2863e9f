#pragma once

#include <string>

namespace bijam {

// An exclusive claim on an output that a long, resumable job writes (a sweep, a
// convergence study): OUTPUT.lock holds the owner's PID under flock(2), so two
// `--resume`s of one output never run the same packings twice and race on their
// parts. The kernel drops the claim when the owner dies (even by SIGKILL), so a
// lock file left behind never blocks a later run.
class OutputLock {
public:
  // Throws InputError (one line, naming the holder's PID) while another process
  // holds the lock, or if the lock file cannot be created.
  explicit OutputLock(const std::string& output);
  ~OutputLock();
  OutputLock(const OutputLock&) = delete;
  OutputLock& operator=(const OutputLock&) = delete;

  const std::string& path() const { return path_; }

private:
  std::string path_;
  int fd_ = -1;
};

// Removes OUTPUT's leftover temporaries (OUTPUT.tmp-<pid>) of writes that a kill
// interrupted; call only while holding OutputLock(output). Returns how many.
std::size_t remove_stale_temporaries(const std::string& output);

} // namespace bijam
