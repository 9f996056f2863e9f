#pragma once

// Running one packing from C++, typed (docs/cpp-api.md has the whole example):
//
//   #include <bijam/backends/run_packing.hpp>
//
//   bijam::RunRequest request;                 // defaults: those of `bijam run`
//   request.composition = bijam::composition_from_xs(0.1, 0.05, 200); // delta, X_S, N
//   request.seed = 1;
//   bijam::FireSettings fire;                  // defaults: those of `bijam run --backend fire`
//   const bijam::RunResult r = bijam::run_packing(request, fire);
//   // r.transitions.count (0, 1, 2), r.transitions.phi_j1, r.transitions.phi_j2, r.converged
//
// A request and settings left at their defaults run what `bijam run` with only --delta, --xs
// (or --fn), -N and --seed runs, to the same bits. Every other option is a field of the request
// or the settings; docs/cpp-api.md lists which. Where the two differ:
// - --persistence is request.locator.persistence for fire but DemSettings::persistence for dem,
//   and request.locator.criterion is ignored (fire reads the energy, dem the pressure).
// - --ftol given alone also switches the relative tolerance off; here set
//   FireSettings::minimisation.relative_force_tolerance = 0 yourself.
// - The backends throw bijam::InputError, before any work, only for settings they cannot run
//   (phi_init < phi0 < phi_max broken, a step or resolution <= 0, an unknown minimiser, a DEM
//   rate outside (0, 0.1]); the bounds the command line adds so that no run is endless
//   (--max-iterations at most 1e8, --phi-step at least 1e-6, ...) are not checked here.
// - request.progress, if set, receives the progress lines `bijam run` prints on stderr; writing
//   the run file of `-o` is write_run_file(path, result) of io/run_record.hpp.
#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "backends/run_spec.hpp"
#include "dem/dem_backend.hpp"
#include "fire/fire_backend.hpp"

namespace bijam {

// A RunSpec whose backend is the one its settings belong to. execute() gives a backend its
// defaults, silently, for settings of another type, so a hand-made
// RunSpec{.backend = "dem", .settings = FireSettings{}} would run DEM's defaults.
RunSpec make_run_spec(RunRequest request, FireSettings settings = {});
RunSpec make_run_spec(RunRequest request, DemSettings settings);

// One packing: execute(make_run_spec(request, settings)), on the calling thread's
// loop_threads() threads (packing/loop_threads.hpp: 1 unless a LoopThreads scope says otherwise;
// the results are the same bits for any count).
RunResult run_packing(RunRequest request, FireSettings settings = {});
RunResult run_packing(RunRequest request, DemSettings settings);

} // namespace bijam
