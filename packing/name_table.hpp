#pragma once

#include "packing/named_registry.hpp"

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// The names of an enum's values, written once beside the enum as
//   inline constexpr NameTable<Rule, 2> rule_names{{{Rule::A, "a"}, {Rule::B, "b"}}};
// and used for parsing options, help texts, messages and the names a result file
// records, so the app and the files never spell them a second time.
namespace bijam {

template <class E, std::size_t N> struct NameTable {
  std::array<std::pair<E, const char*>, N> entries;

  constexpr const char* name(E value) const {
    for (const auto& [v, n] : entries)
      if (v == value)
        return n;
    return "?";
  }

  // "a, b or c", for help texts and messages.
  std::string names_text() const {
    std::vector<std::string> names;
    for (const auto& entry : entries)
      names.emplace_back(entry.second);
    return bijam::names_text(names);
  }

  // Throws InputError "unknown <what> '<name>': allowed are ..." for anything else.
  E parse(std::string_view name, std::string_view what) const {
    for (const auto& [v, n] : entries)
      if (name == n)
        return v;
    throw_unknown_name(what, name, names_text());
  }

  bool contains(std::string_view name) const {
    for (const auto& [v, n] : entries)
      if (name == n)
        return true;
    return false;
  }
};

} // namespace bijam
