#pragma once

#include "packing/name_table.hpp"

namespace bijam {

enum class DampingRegime {
  Paper,      // restitution-only contact damping (plus background damping while relaxing)
  Overdamped, // strong background damping, of order 1/t_c: quasi-static motion
};

inline constexpr NameTable<DampingRegime, 2> damping_regime_names{
    {{{DampingRegime::Paper, "paper"}, {DampingRegime::Overdamped, "overdamped"}}}};

} // namespace bijam
