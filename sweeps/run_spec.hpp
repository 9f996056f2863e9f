#pragma once

#include "backbone/run_request.hpp"
#include "backbone/run_result.hpp"
#include "dem/dem_backend.hpp"
#include "fire/fire_backend.hpp"

#include <functional>
#include <string>
#include <vector>

namespace bijam {

// One fully specified run: which backend, and everything both backends need.
struct RunSpec {
  std::string backend = "fire";
  RunRequest request;
  FireSettings fire;
  DemSettings dem;
};

RunResult execute(const RunSpec& spec);

// Turns `bijam run` arguments into a RunSpec, validating them (throws InputError).
// The command line owns the option definitions; sweeps receive this so that a
// grid file's [options] mean exactly what they mean on the command line.
using RunArgumentParser = std::function<RunSpec(const std::vector<std::string>& arguments)>;

} // namespace bijam
