#pragma once

#include "packing/error.hpp"

#include <deque>
#include <functional>
#include <mutex>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

// The one registration mechanism for what is chosen by name at run time: backends, minimisers,
// protocols, configuration formats, commands. A registry is built on first use from the
// built-in entries (a function listing them, so the linker cannot drop them and no static
// initialisation order matters); a new entry is its own file plus one line in that list, or
// an add() call (a test registers one of its own that way). Contact laws are the compile-time
// counterpart (packing/contact_law_registry.hpp: a std::variant, so the force loop is inlined
// per law); they share the names text and the unknown-name message below.
namespace bijam {

// "a", "a or b", "a, b or c": how every list of allowed names is written.
inline std::string names_text(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t k = 0; k < names.size(); ++k)
    out += (k == 0 ? "" : k + 1 == names.size() ? " or " : ", ") + names[k];
  return out;
}

// The one line a name that is not allowed gets: "unknown <what> '<name>': allowed are <allowed>"
// (a caller may put its context before it, as the grid reader does).
inline std::string unknown_name_message(std::string_view what, std::string_view name,
                                        std::string_view allowed) {
  return "unknown " + std::string(what) + " '" + std::string(name) + "': allowed are " +
         std::string(allowed);
}

[[noreturn]] inline void throw_unknown_name(std::string_view what, std::string_view name,
                                            std::string_view allowed) {
  throw InputError(unknown_name_message(what, name, allowed));
}

template <class Entry> class NamedRegistry {
public:
  using Named = std::pair<std::string, Entry>;

  // `what` names the kind in messages ("minimiser", "configuration format").
  NamedRegistry(std::string what, const std::function<std::vector<Named>()>& builtins)
      : what_(std::move(what)) {
    for (Named& n : builtins())
      add(std::move(n.first), std::move(n.second));
  }

  // False if the name is empty or taken: the first registration of a name stays.
  bool add(std::string name, Entry entry) {
    if (name.empty())
      return false;
    std::lock_guard lock(mutex_);
    for (const Named& n : entries_)
      if (n.first == name)
        return false;
    entries_.emplace_back(std::move(name), std::move(entry));
    return true;
  }

  // The entry of that name (its address stays valid as entries are added), or nullptr.
  const Entry* find_if_present(std::string_view name) const {
    std::lock_guard lock(mutex_);
    for (const Named& n : entries_)
      if (n.first == name)
        return &n.second;
    return nullptr;
  }

  // Throws InputError naming the allowed entries for an unknown name.
  const Entry& find(std::string_view name) const {
    if (const Entry* e = find_if_present(name))
      return *e;
    throw_unknown_name(what_, name, names_text());
  }

  bool contains(std::string_view name) const { return find_if_present(name) != nullptr; }

  // In registration order, the built-in ones first.
  std::vector<std::string> names() const {
    std::lock_guard lock(mutex_);
    std::vector<std::string> out;
    out.reserve(entries_.size());
    for (const Named& n : entries_)
      out.push_back(n.first);
    return out;
  }

  // Every entry with its name, in registration order.
  std::vector<std::pair<std::string, const Entry*>> entries() const {
    std::lock_guard lock(mutex_);
    std::vector<std::pair<std::string, const Entry*>> out;
    for (const Named& n : entries_)
      out.emplace_back(n.first, &n.second);
    return out;
  }

  std::string names_text() const { return bijam::names_text(names()); }
  const std::string& what() const { return what_; }

private:
  std::string what_;
  mutable std::mutex mutex_;
  std::deque<Named> entries_; // a deque: references stay valid as entries are added
};

} // namespace bijam
