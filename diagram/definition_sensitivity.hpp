#pragma once

#include "backbone/contact_network.hpp"
#include "backbone/run_result.hpp"
#include "diagram/diagram_features.hpp"

#include <string>
#include <vector>

// Where the second-transition region lies under each definition the paper leaves
// open: the backbone rule (pruned rigid cluster or Z >= 4 for disks, Z >= 5 for spheres) and
// the n_S normalisation (per species or over all particles), from the same stored runs
// re-analysed.
namespace bijam {

struct DefinitionOutcome {
  BackboneRule rule = BackboneRule::Pruned;
  bool of_all = false;                    // n_S over all particles rather than per species
  int dimension = 2;                      // of the runs: the paper rule is Z >= dimension + 2
  bool is_default = false;                // the definition the runs were made with
  std::string error;                      // why this definition could not be applied (old traces)
  std::size_t runs = 0, two = 0;          // runs re-analysed, and with two transitions
  std::size_t points = 0, points_two = 0; // grid points, and with two transitions in most runs
  EmergingPoint emerging;
  double max_delta_two = 0.0, max_xs_two = 0.0; // over those points, NaN if none
  std::vector<PointAverage> averages;           // the re-located runs' grid averages
};

// Each stored run of a sweep (in table order) re-analysed under the four definitions.
std::vector<DefinitionOutcome> definition_sensitivity(const std::vector<RunResult>& runs,
                                                      CompositionAxis axis);

// "pruned, N_S^c / N_S", "Z >= 4, N_S^c / N" (Z >= 5 for spheres) and the like.
std::string definition_name(const DefinitionOutcome& o);

// The report.md section: a table, one row per definition.
std::string definition_sensitivity_markdown(const std::vector<DefinitionOutcome>& outcomes);

} // namespace bijam
