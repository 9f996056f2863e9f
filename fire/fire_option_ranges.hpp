#pragma once

#include "backbone/run_request.hpp"
#include "fire/fire_settings.hpp"

#include <cstdint>
#include <string>

// The FIRE backend's option ranges: the backend owns them, the entry
// (backends/fire_entry.cpp) only parses `bijam run`'s options, or a grid file's [options],
// into FireOptionValues and calls checked_fire_settings. The messages name the options.
namespace bijam {

// Bounds that keep every run finite (said in the messages).
inline constexpr double min_phi_step = 1e-6;
// A bisection cannot narrow below the spacing of doubles near phi (~1e-16); the bound keeps
// every bisection to a few dozen minimisations.
inline constexpr double min_resolution = 1e-12;
inline constexpr double max_resolution = 0.1;
inline constexpr std::int64_t max_minimiser_iterations = 100'000'000;
inline constexpr std::int64_t max_above_points = 1000;

// The options as given, before their ranges are checked: counts are signed so that a
// negative one is refused in the option's words rather than wrapped.
struct FireOptionValues {
  FireSettings settings; // every other option, as parsed
  std::string protocol = fire_protocol_name(FireProtocol::Decompress);
  std::int64_t above_points = 0;
  std::int64_t max_iterations = static_cast<std::int64_t>(settings.minimisation.max_iterations);
  double energy_threshold = LocatorOptions{}.energy_threshold;
  // --ftol given alone switches the relative tolerance off; given with --ftol-relative > 0,
  // the two exclude each other.
  bool ftol_given = false;
  bool ftol_relative_given = false;
};

// The settings the values ask for, each checked against its range; sets what FIRE decides of
// the request (its energy criterion and threshold). Throws InputError naming the option and
// what is allowed.
FireSettings checked_fire_settings(const FireOptionValues& values, RunRequest& request);

} // namespace bijam
