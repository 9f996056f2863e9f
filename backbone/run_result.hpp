#pragma once

#include "backbone/state.hpp"
#include "backbone/trace.hpp"
#include "backbone/transitions.hpp"
#include "packing/composition.hpp"

#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <variant>
#include <vector>

namespace bijam {

// Seeds are unsigned 64-bit (a seed beyond 2^63 must read back as typed).
using ParameterValue = std::variant<bool, std::int64_t, std::uint64_t, double, std::string>;

// Every parameter a run used, in the order it was recorded; stored as HDF5
// attributes so a result file says how it was made.
struct Parameters {
  std::vector<std::pair<std::string, ParameterValue>> values;
  void set(const std::string& key, ParameterValue v);
  const ParameterValue* find(const std::string& key) const;
};

// What either backend returns for one packing.
struct RunResult {
  std::string backend;   // "fire" or "dem"
  std::string contact;   // "harmonic" or "hertz"
  std::string minimiser; // empty for dem
  std::uint64_t seed = 0;
  Composition composition;
  Parameters parameters;
  std::vector<Trace> traces; // compression, decompression, ...
  Transitions transitions;
  std::optional<FullState> state_j1, state_j2;
  double wall_seconds = 0.0;
  std::size_t force_evaluations = 0;
  std::size_t minimisations = 0; // fire
  std::size_t steps = 0;         // dem
  bool converged = true;         // every minimisation / stage reached its criterion
  std::vector<std::string> warnings;

  const Trace* trace(const std::string& branch) const;
};

} // namespace bijam
