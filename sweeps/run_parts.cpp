#include "sweeps/run_parts.hpp"

#include "io/atomic_file.hpp"
#include "io/run_record.hpp"
#include "sweeps/grid.hpp"

#include <filesystem>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace bijam {

namespace fs = std::filesystem;

std::string RunParts::finished_path(const std::string& key) const {
  return fmt::format("{}/{}.h5", folder_, key);
}

std::string RunParts::failed_path(const std::string& key) const {
  return fmt::format("{}/{}.failed", folder_, key);
}

FoundPart RunParts::find(const std::string& key) const {
  FoundPart found;
  if (const std::string part = finished_path(key); fs::exists(part)) {
    found.state = FoundPart::State::Finished;
    found.path = part;
  } else if (const std::string failure = failed_path(key); fs::exists(failure)) {
    found.state = FoundPart::State::Failed;
    found.error = read_text(failure);
  }
  return found;
}

void RunParts::create() const {
  fs::create_directories(folder_);
}

void RunParts::remove_temporaries() const {
  if (!fs::exists(folder_))
    return;
  for (const auto& entry : fs::directory_iterator(folder_))
    if (entry.path().filename().string().find(".tmp-") != std::string::npos)
      fs::remove(entry.path());
}

std::string RunParts::record_finished(const std::string& key, const RunResult& result) const {
  const std::string part = finished_path(key);
  write_run_file(part, result);
  return part;
}

void RunParts::record_failed(const std::string& key, const std::string& error) const {
  write_text_atomically(failed_path(key), error);
}

std::optional<std::string> RunParts::marker(const std::string& name) const {
  const std::string path = folder_ + "/" + name;
  if (!fs::exists(path))
    return std::nullopt;
  return read_text(path);
}

void RunParts::write_marker(const std::string& name, const std::string& text) const {
  write_text_atomically(folder_ + "/" + name, text);
}

std::string grid_task_key(std::size_t task) {
  return fmt::format("task-{:06d}", task);
}

std::string batch_task_key(const std::string& name, const std::vector<std::string>& arguments) {
  std::string joined;
  for (const std::string& a : arguments)
    joined += a + '\0';
  return fmt::format("{}-{}", name, fnv1a_hex(joined).substr(0, 12));
}

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

} // namespace bijam
