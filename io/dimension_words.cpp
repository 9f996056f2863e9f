#include "io/dimension_words.hpp"

#include "backbone/contact_network.hpp"
#include "packing/dimension.hpp"

#include <fmt/format.h>

namespace bijam {

namespace {

DimensionWords make_words(int d) {
  DimensionWords w;
  w.dimension = d;
  w.disks = particle_noun(d);
  // The plural is the one the user-facing messages already share; the singular drops its s.
  w.disk = w.disks.substr(0, w.disks.size() - 1);
  w.area = d == 3 ? "volume" : "area";
  w.areas = w.area + "s";
  w.square = d == 3 ? "cubic" : "square";
  w.xy = "(x";
  for (int k = 1; k < d; ++k)
    w.xy += fmt::format(", {}", "xyz"[k]);
  w.xy += ")";
  w.delta_d = fmt::format("delta^{}", d);
  // The virial pressure is a force per (d - 1)-dimensional area.
  w.pressure = d - 1 == 1 ? std::string("F_0/d_L") : fmt::format("F_0/d_L^{}", d - 1);
  w.core = pruned_min_contacts(d);
  w.rigid = paper_min_contacts(d);
  w.marginal = w.rigid - 1;
  w.isostatic = fmt::format("{} N' - {}", d, d - 1);
  return w;
}

} // namespace

const DimensionWords& dimension_words(int dimension) {
  check_dimension(dimension);
  static const DimensionWords words[] = {make_words(2), make_words(3)};
  return words[dimension - min_dimension];
}

std::string in_words(std::string_view wording, const DimensionWords& w) {
  if (wording.find('{') == std::string_view::npos)
    return std::string(wording);
  return fmt::format(fmt::runtime(wording), fmt::arg("disk", w.disk), fmt::arg("disks", w.disks),
                     fmt::arg("area", w.area), fmt::arg("areas", w.areas),
                     fmt::arg("square", w.square), fmt::arg("xy", w.xy),
                     fmt::arg("delta_d", w.delta_d), fmt::arg("pressure", w.pressure),
                     fmt::arg("core", w.core), fmt::arg("marginal", w.marginal),
                     fmt::arg("rigid", w.rigid), fmt::arg("isostatic", w.isostatic));
}

} // namespace bijam
