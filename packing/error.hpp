#pragma once

#include <stdexcept>
#include <string>

namespace bijam {

// Raised for anything the user asked for that is not allowed; the CLI turns it
// into one line on stderr and exit status 2.
class InputError : public std::runtime_error {
public:
  explicit InputError(const std::string& what) : std::runtime_error(what) {}
};

} // namespace bijam
