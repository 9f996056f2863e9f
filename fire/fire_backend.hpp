#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "fire/fire_settings.hpp"

namespace bijam {

// Quasi-static compress-and-minimise, following settings.protocol, a row of the protocol
// table (fire/fire_protocols.hpp). Decompress (fire/decompress_protocol.hpp): phi_init ->
// phi0 (one affine jump and a minimisation), steps up to phi_max and back down to phi0
// minimising at each, then bisection of phi_J1 (energy threshold) and phi_J2 (n_S threshold)
// on the decompression branch. Quench: see fire/quench_protocol.hpp. Throws InputError for
// settings out of range or an unknown protocol or minimiser.
RunResult run_fire(const RunRequest& request, const FireSettings& settings);

} // namespace bijam
