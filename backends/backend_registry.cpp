#include "backends/backend_registry.hpp"

#include "backends/builtin_backends.hpp"
#include "packing/error.hpp"

#include <deque>
#include <fmt/format.h>
#include <mutex>

namespace bijam {

namespace {

struct Registry {
  Registry() {
    for (auto make : detail::builtin_backends)
      entries.push_back(make());
  }
  std::mutex mutex;
  std::deque<Backend> entries; // a deque: references stay valid as entries are added
};

// Built on first use, so a lookup from any static initialiser or thread finds
// the built-in backends already there.
Registry& registry() {
  static Registry r;
  return r;
}

} // namespace

bool register_backend(Backend backend) {
  if (backend.name.empty() || !backend.run)
    return false;
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  for (const Backend& b : r.entries)
    if (b.name == backend.name)
      return false;
  r.entries.push_back(std::move(backend));
  return true;
}

const Backend& find_backend(std::string_view name) {
  Registry& r = registry();
  {
    std::lock_guard lock(r.mutex);
    for (const Backend& b : r.entries)
      if (b.name == name)
        return b;
  }
  std::string allowed;
  for (const std::string& n : backend_names())
    allowed += (allowed.empty() ? "" : ", ") + n;
  throw InputError(fmt::format("unknown backend '{}': allowed are {}", name, allowed));
}

std::vector<const Backend*> backends() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<const Backend*> out;
  for (const Backend& b : r.entries)
    out.push_back(&b);
  return out;
}

std::vector<std::string> backend_names() {
  std::vector<std::string> names;
  for (const Backend* b : backends())
    names.push_back(b->name);
  return names;
}

} // namespace bijam
