#include "sweeps/run_parts.hpp"

#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace bijam {

std::string read_text(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string progress_duration(double s) {
  if (!(s >= 0.0) || s > 1e8)
    return "?";
  const auto t = static_cast<long>(s + 0.5);
  if (t >= 3600)
    return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60)
    return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

} // namespace bijam
