#pragma once

#include <stdexcept>
#include <string>

namespace bijam {

// A DEM run that went unstable: NaN in the state, or an overlap beyond the guard.
// Not an InputError: the input was allowed, the integration failed, and the CLI
// must say so (with the stage and phi) rather than blame the user's syntax.
class DemInstability : public std::runtime_error {
public:
  DemInstability(const std::string& stage, double phi, const std::string& what)
      : std::runtime_error(what), stage_(stage), phi_(phi) {}
  const std::string& stage() const { return stage_; }
  double phi() const { return phi_; }

private:
  std::string stage_;
  double phi_;
};

} // namespace bijam
