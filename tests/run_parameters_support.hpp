#pragma once

// A run's recorded numeric parameter as a double, whichever of double or integer it was
// stored as; a missing key fails the test.
#include "backbone/run_result.hpp"

#include <catch2/catch.hpp>

#include <cstdint>
#include <string>
#include <variant>

namespace bijam::test {

inline double number(const RunResult& r, const std::string& key) {
  const ParameterValue* v = r.parameters.find(key);
  REQUIRE(v);
  if (const auto* d = std::get_if<double>(v))
    return *d;
  return static_cast<double>(std::get<std::int64_t>(*v));
}

} // namespace bijam::test
