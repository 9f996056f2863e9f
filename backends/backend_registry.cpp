#include "backends/backend_registry.hpp"

#include "backends/builtin_backends.hpp"
#include "packing/named_registry.hpp"

namespace bijam {

namespace {

// Built on first use, so a lookup from any static initialiser or thread finds the built-in
// backends already there.
NamedRegistry<Backend>& registry() {
  static NamedRegistry<Backend> r("backend", [] {
    std::vector<NamedRegistry<Backend>::Named> all;
    for (auto make : detail::builtin_backends) {
      Backend b = make();
      std::string name = b.name;
      all.emplace_back(std::move(name), std::move(b));
    }
    return all;
  });
  return r;
}

} // namespace

bool register_backend(Backend backend) {
  if (!backend.run)
    return false;
  std::string name = backend.name;
  return registry().add(std::move(name), std::move(backend));
}

const Backend& find_backend(std::string_view name) {
  return registry().find(name);
}

std::vector<const Backend*> backends() {
  std::vector<const Backend*> out;
  for (const auto& named : registry().entries())
    out.push_back(named.second);
  return out;
}

std::vector<std::string> backend_names() {
  return registry().names();
}

} // namespace bijam
