#pragma once

#include <cstddef>

namespace bijam {

// The exact two-sided sign test (McNemar's test for paired binary outcomes): of
// `plus + minus` discordant pairs, `plus` went one way. Returns the probability,
// if either way were equally likely, of a split at least as uneven as this one
// (1 with no discordant pair).
double sign_test_p(std::size_t plus, std::size_t minus);

} // namespace bijam
