#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"

#include <any>
#include <cstddef>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
class Option;
} // namespace CLI

namespace bijam {

// A backend's own settings (FireSettings, DemSettings, ...), as its options
// parser made them; empty: the backend's defaults.
using BackendSettings = std::any;

// One backend's options, bound to a command line (`bijam run` and the [options]
// of a grid file, which go through the same parser).
class BackendOptions {
public:
  virtual ~BackendOptions() = default;
  // Every option this backend added: given with another backend, each is refused.
  virtual std::vector<CLI::Option*> options() const = 0;
  // After parsing, with the request's shared options already checked: the
  // validated settings. Sets what the backend decides of the request (its
  // rigidity criterion; --persistence, if given, wherever the backend reads it).
  // Throws InputError naming what is wrong and what is allowed.
  virtual BackendSettings settings(RunRequest& request,
                                   std::optional<std::size_t> persistence) const = 0;
};

// A registry entry: what `--backend NAME` runs and how its options are read.
struct Backend {
  std::string name;
  std::string summary;                 // a few words for --backend's help
  std::size_t default_persistence = 1; // for --persistence's help
  // Adds this backend's options to a command; empty: it has none of its own
  // (then --persistence goes to the request's locator).
  std::function<std::unique_ptr<BackendOptions>(CLI::App&)> add_options;
  // One run; throws InputError for settings it refuses.
  std::function<RunResult(const RunRequest&, const BackendSettings&)> run;
};

} // namespace bijam
