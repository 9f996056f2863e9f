#include "io/parameter_units.hpp"

#include "io/dimension_words.hpp"

#include <array>
#include <utility>

namespace bijam {

namespace {

// Units are wordings of io/dimension_words.hpp ({pressure}), filled in for the run's dimension.
using Entry = std::pair<std::string_view, std::string_view>;

constexpr auto units = std::to_array<Entry>({
    // The request and the composition (protocol/protocol_run.cpp).
    {"backend", "text"},
    {"contact", "text"},
    {"E_star", "F_0/d_L^2"},
    {"k", "F_0/d_L"},
    {"seed", "index"},
    {"delta", "1"},
    {"xs_requested", "1"},
    {"xs", "1"},
    {"fn", "1"},
    {"N", "count"},
    {"N_L", "count"},
    {"N_S", "count"},
    {"initial_configuration", "text"},
    {"phi_init", "1"},
    {"phi0", "1"},
    {"phi_max", "1"},
    {"skin", "d_L"},
    // The transition definitions (backbone/transitions.hpp).
    {"backbone_rule", "text"},
    {"contact_energy_floor", "F_0 d_L"},
    {"ns_threshold", "1"},
    {"ns_normalisation", "text"},
    {"j2_min_gap", "1"},
    {"j2_min_rise", "1"},
    {"ns1_window", "1"},
    {"min_nl", "1"},
    {"rigidity", "text"},
    {"rigidity_criterion", "text"},
    {"persistence", "count"},
    {"energy_threshold", "F_0 d_L"},
    {"pressure_threshold", "{pressure}"},
    {"reanalysed", "flag"},
    {"reanalysis", "text"},
    // FIRE (fire/fire_backend.hpp).
    {"protocol", "text"},
    {"minimiser", "text"},
    {"decompression_minimiser", "text"},
    {"phi_step", "1"},
    {"j1_resolution", "1"},
    {"j2_resolution", "1"},
    {"quench_step", "1"},
    {"quench_max_steps", "count"},
    {"quench_second_transition", "flag"},
    {"above_points", "count"},
    {"above_min", "1"},
    {"above_max", "1"},
    {"force_tolerance", "F_0"},
    {"relative_force_tolerance", "1"},
    {"energy_floor_per_particle", "F_0 d_L"},
    {"max_iterations", "count"},
    // DEM (dem/dem_backend.hpp).
    {"units", "text"},
    {"rate", "1/t_c"},
    {"decompression_rate", "1/t_c"},
    {"decompression_ratio", "1"},
    {"compaction_rate", "1/t_c"},
    {"rate_definition", "text"},
    {"restitution", "1"},
    {"damping", "text"},
    {"damping_psi", "1"},
    {"damping_psi_closed_form", "1"},
    {"background_damping", "1/t_c"},
    {"relax_damping", "1/t_c"},
    {"steps_per_collision", "count"},
    {"t_c", "t_c_unit"},
    {"t_c_unit", "text"},
    {"t_c_min", "t_c"},
    {"t_c_min_pair", "text"},
    {"dt", "t_c"},
    {"reference_strain", "1"},
    {"v0", "d_L/t_c"},
    {"relax_kinetic_threshold", "F_0 d_L"},
    {"relax_max_time", "t_c"},
    {"sample_dphi", "1"},
    {"decompression_margin", "1"},
    {"overlap_guard", "1"},
    {"gas_pressure_below_j1", "{pressure}"},
    {"steps", "count"},
    {"neighbour_rebuilds", "count"},
    {"relaxed", "flag"},
});

// stage_<I|II|III|IV>_<field>: one DEM stage's record.
constexpr auto stage_units = std::to_array<Entry>({
    {"phi_start", "1"},
    {"phi_end", "1"},
    {"duration", "t_c"},
    {"steps", "count"},
    {"dt", "t_c"},
    {"background_damping", "1/t_c"},
    {"list_builds", "count"},
});

} // namespace

std::string parameter_units(std::string_view key, int dimension) {
  for (const auto& [name, unit] : units)
    if (key == name)
      return in_words(unit, dimension_words(dimension));
  constexpr std::string_view prefix = "stage_";
  if (key.substr(0, prefix.size()) == prefix) {
    const std::string_view rest = key.substr(prefix.size());
    const auto cut = rest.find('_');
    if (cut != std::string_view::npos)
      for (const auto& [name, unit] : stage_units)
        if (rest.substr(cut + 1) == name)
          return std::string(unit);
  }
  return {};
}

} // namespace bijam
