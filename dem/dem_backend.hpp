#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "dem/damping_regime.hpp"
#include "dem/dem_settings.hpp"
#include "dem/dem_settings_check.hpp"
#include "dem/instability.hpp"
#include "packing/contact_law.hpp"

namespace bijam {

// The pressure threshold used when DemSettings::pressure_threshold is 0.
double dem_default_pressure_threshold(const ContactLaw& law);

// The DEM protocol named by settings.protocol (the paper's four-stage protocol,
// Supplemental Material, Sec. I, by default; dem/dem_protocol.hpp). Throws
// InputError for bad settings and DemInstability if the integration blows up.
RunResult run_dem(const RunRequest& request, const DemSettings& settings);

} // namespace bijam
