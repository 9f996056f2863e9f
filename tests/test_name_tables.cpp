// Every enum's names are written once, beside the enum, and both directions
// (parsing an option, recording a result) go through that table.
#include "backbone/contact_network.hpp"
#include "backbone/run_request.hpp"
#include "backbone/transitions.hpp"
#include "dem/damping_regime.hpp"
#include "fire/fire_backend.hpp"
#include "io/configuration_io.hpp"
#include "packing/error.hpp"
#include "packing/name_table.hpp"

#include <catch2/catch.hpp>

#include <set>
#include <string>

using namespace bijam;

namespace {

template <class E, std::size_t N>
void check_table(const NameTable<E, N>& table, const std::string& what) {
  std::set<std::string> seen;
  for (const auto& [value, name] : table.entries) {
    INFO(what << ": " << name);
    CHECK(seen.insert(name).second);
    CHECK(table.parse(name, what) == value);
    CHECK(std::string(table.name(value)) == name);
    CHECK(table.contains(name));
  }
  CHECK_FALSE(table.contains("nonsense"));
  try {
    (void)table.parse("nonsense", what);
    FAIL("an unknown name was accepted");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) ==
          "unknown " + what + " 'nonsense': allowed are " + table.names_text());
  }
}

} // namespace

TEST_CASE("each enum's name table parses what it names and nothing else", "[names]") {
  check_table(backbone_rule_names, "backbone rule");
  check_table(ns_normalisation_names, "--ns-fraction");
  check_table(damping_regime_names, "damping regime");
  check_table(fire_protocol_names, "protocol");
  check_table(configuration_format_names, "configuration format");
  CHECK(damping_regime_names.names_text() == "paper or overdamped");
  CHECK(configuration_format_names.names_text() == "lammps-dump, lammps-data or xyz");
}

TEST_CASE("a run records the names of its table", "[names]") {
  RunRequest r;
  r.network.rule = BackboneRule::Paper;
  r.locator.ns_of_all = false;
  Parameters p;
  record_request_parameters(p, r);
  const ParameterValue* rule = p.find("backbone_rule");
  const ParameterValue* ns = p.find("ns_normalisation");
  REQUIRE(rule);
  REQUIRE(ns);
  CHECK(std::get<std::string>(*rule) == "paper");
  CHECK(std::get<std::string>(*ns) == "species");
}
