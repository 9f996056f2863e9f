#pragma once

#include "backbone/packing_analysis.hpp"
#include "io/run_record.hpp"

#include <cstdint>
#include <string>
#include <vector>

// The file `bijam analyse -o` writes: the states it analysed, each stored as a run
// stores its transition states (so `bijam render` and `bijam export` read them),
// beside the analysis' numbers, one 1-element dataset per summary key with its
// units and description.
//
//   /                    attributes: program = "bijam", kind = "analysis", schema,
//                        version, input (the path read), input_format, contact, rule,
//                        length_scale, minimiser ("" when not relaxed), provenance_*
//   /states/<name>       as in a run file (io/run_record.hpp), with class (the rule's),
//                        class_pruned and class_z4
//   /analysis/<name>     one dataset per analysis_summary key
// <name> is "input" (as read) and, with --minimise, "minimised" (after relaxing).
namespace bijam {

inline constexpr const char* analysis_kind = "analysis";
inline constexpr std::int64_t analysis_schema = 1;

struct AnalysedState {
  std::string name; // "input" or "minimised"
  PackingAnalysis analysis;
  // Filled for the minimised state only.
  std::string minimiser;
  bool minimiser_converged = true;
  std::size_t force_evaluations = 0;
};

struct AnalysisRecord {
  std::string input, input_format, contact;
  std::string rule;          // the backbone rule of the stored class: pruned or paper
  double length_scale = 1.0; // the input's lengths times this are bijam's (d_L = 1)
  std::vector<AnalysedState> states;
};

// The summary of one analysed state: the one list of keys behind `analyse --json`,
// the file's /analysis datasets and the printed summary. Keys, in order:
//   N, N_L, N_S, delta, xs, box, phi, contact, rule, contacts, Z, P, E, alpha,
//   alpha_max, rigid, energy_threshold, then for each rule (pruned_, z4_):
//   <r>backbone_L, <r>backbone_S, <r>marginal_L, <r>marginal_S, <r>rattlers_L,
//   <r>rattlers_S, <r>n_L, <r>n_S, <r>n_L_of_all, <r>n_S_of_all, <r>Z_backbone,
//   <r>backbone_contacts, <r>isostatic_contacts, <r>excess_contacts; then, for a
//   minimised state, minimiser, converged, force_evaluations.
Summary analysis_summary(const AnalysedState& s, const std::string& contact);
// The units and description of an analysis_summary key (empty for an unknown one), in the
// words of the state's dimension (io/dimension_words.hpp).
SummaryKeyDoc analysis_key_doc(const std::string& key, int dimension);

// Written atomically: a file at path is always complete.
void write_analysis_file(const std::string& path, const AnalysisRecord& record);
bool is_analysis_file(const std::string& path);
struct StoredAnalysis {
  std::string contact;                                   // the law the states were analysed with
  std::string rule;                                      // the backbone rule of their class
  std::vector<std::pair<std::string, FullState>> states; // by name, in the file's order
};
// Throws InputError for a file that is not an analysis file, of another schema,
// or damaged.
StoredAnalysis read_analysis_file(const std::string& path);

} // namespace bijam
