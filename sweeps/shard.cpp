#include "sweeps/shard.hpp"

#include "packing/error.hpp"

#include <charconv>
#include <fmt/format.h>

namespace bijam {

Shard parse_shard(const std::string& spec) {
  const auto slash = spec.find('/');
  Shard s;
  auto number = [&](std::string_view part, std::size_t& out) {
    const auto* end = part.data() + part.size();
    auto [ptr, ec] = std::from_chars(part.data(), end, out);
    return ec == std::errc() && ptr == end && !part.empty();
  };
  const std::string_view all(spec);
  if (slash == std::string::npos || !number(all.substr(0, slash), s.k) ||
      !number(all.substr(slash + 1), s.n) || s.n < 1 || s.k < 1 || s.k > s.n)
    throw InputError(
        fmt::format("shard '{}' is not K/N with 1 <= K <= N (for example 3/64)", spec));
  return s;
}

} // namespace bijam
