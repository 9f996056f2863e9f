#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace bijam {

// The most packings one grid file holds; a larger study is several grid files
// (or shards), and a typo such as realisations = 10000000000 is refused up front.
inline constexpr std::size_t max_grid_tasks = 1'000'000;

// A sweep's grid file (TOML): size ratios, compositions (X_S or f_n), seeds, N,
// the backend, and any `bijam run` option under [options].
struct Grid {
  std::string path;
  std::string text; // the file as read, stored with every result
  std::string hash; // FNV-1a 64 of the parsed grid (not of its text: comments do not count), hex
  std::string backend = "fire";
  std::size_t n = 5000;
  std::vector<double> deltas;
  std::string composition_key = "xs"; // "xs" or "fn"
  std::vector<double> compositions;
  std::vector<std::uint64_t> seeds;
  std::vector<std::pair<std::string, std::string>> options; // run option -> value, in file order
};

// One packing of the grid. The index is its place in the stable task order:
// delta outermost, then composition, then seed.
struct Task {
  std::size_t index = 0;
  double delta = 0.0;
  double composition = 0.0;
  std::uint64_t seed = 0;
  // The same task as `bijam run` arguments.
  std::vector<std::string> run_arguments(const Grid& g) const;
};

// Throws InputError with one line naming the problem (a key it does not know,
// an empty or out-of-range list, a value of the wrong type).
Grid parse_grid(const std::string& text, const std::string& path);
Grid load_grid(const std::string& path);

std::vector<Task> grid_tasks(const Grid& g);

std::string fnv1a_hex(const std::string& text);

} // namespace bijam
