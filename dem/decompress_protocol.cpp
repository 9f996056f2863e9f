// The paper's four-stage protocol (Supplemental Material, Sec. I): the random start
// compacted to phi0 (I), relaxed there (II), compressed to phi_max (III) and decompressed
// decompression_ratio times slower (IV), the transitions read on IV.
#include "backbone/transitions.hpp"
#include "dem/builtin_dem_protocols.hpp"
#include "dem/dem_stages.hpp"

#include <optional>

namespace bijam::detail {

namespace {

// Stage IV may end decompression_margin below phi_J1 once the trace has settled it.
BranchSettled below_settled_j1(const DemRun& dem) {
  return [&dem](const Trace& trace, double phi) {
    if (dem.settings.decompression_margin <= 0.0)
      return false;
    const std::optional<double> j1 = settled_phi_j1(trace, dem.loc);
    return j1 && phi <= *j1 - dem.settings.decompression_margin;
  };
}

DemBranches compact_relax_compress_decompress(DemRun& dem) {
  compact_to_phi0(dem, "I");
  relax_at_phi0(dem, "II");
  const auto never = [](const Trace&, double) { return false; };
  // Stage III's configurations are not needed: the transitions are read on IV.
  DemBranches out;
  std::vector<RecordedBranch>& branches = out.branches;
  branches.reserve(2);
  branches.push_back(RecordedBranch::trace_only("compression"));
  sweep_branch(dem, "III", branches[0], dem.l0, dem.l_max, dem.settings.rate, never);
  branches.emplace_back("decompression", dem.loc);
  RecordedBranch& decompression = branches[1];
  decompression.add(branches[0].trace.states.back(), dem.sys.packing(), dem.sys.kinetic_energy());
  sweep_branch(dem, "IV", decompression, dem.l_max, dem.l0,
               dem.settings.rate / dem.settings.decompression_ratio, below_settled_j1(dem));
  out.located = 1;
  return out;
}

} // namespace

DemProtocol dem_decompress_protocol() {
  return {"the paper's four stages: compact to phi0, relax, compress to phi_max, decompress "
          "slower; the transitions read on the decompression",
          compact_relax_compress_decompress};
}

} // namespace bijam::detail
