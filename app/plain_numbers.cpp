#include "app/plain_numbers.hpp"

#include "packing/error.hpp"

#include <charconv>
#include <cmath>
#include <fmt/format.h>

namespace bijam::app {

namespace {

template <class T> bool whole(const std::string& s, T& v) {
  // from_chars takes no leading '+', which a person may type.
  const char* begin = s.data() + (s.size() > 1 && s[0] == '+' && s[1] != '-' ? 1 : 0);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(begin, end, v);
  return begin != end && ec == std::errc() && ptr == end;
}

bool real(const std::string& s, double& v) {
  const char* begin = s.data() + (s.size() > 1 && s[0] == '+' && s[1] != '-' ? 1 : 0);
  const char* end = s.data() + s.size();
  const auto [ptr, ec] = std::from_chars(begin, end, v, std::chars_format::general);
  return begin != end && ec == std::errc() && ptr == end && std::isfinite(v);
}

std::string integer_check(const std::string& s) {
  std::int64_t v = 0;
  if (whole(s, v))
    return {};
  return fmt::format("'{}' is not a whole number from {} to {} (decimal digits)", s, INT64_MIN,
                     INT64_MAX);
}

std::string unsigned_check(const std::string& s) {
  std::uint64_t v = 0;
  if (whole(s, v))
    return {};
  return fmt::format("'{}' is not a whole number from 0 to {} (decimal digits)", s, UINT64_MAX);
}

std::string real_check(const std::string& s) {
  double v = 0.0;
  if (real(s, v))
    return {};
  return fmt::format("'{}' is not a finite decimal number (such as 0.15 or 1e-3)", s);
}

} // namespace

void require_plain_numbers(CLI::App& command) {
  for (CLI::Option* o : command.get_options()) {
    // A checked option's type name carries its checks after a ':' ("UINT:UINT in [1 - 1024]").
    const std::string full = o->get_type_name();
    const std::string type = full.substr(0, full.find(':'));
    if (type == "INT")
      o->check(CLI::Validator(integer_check, "", "plain integer"));
    else if (type == "UINT")
      o->check(CLI::Validator(unsigned_check, "", "plain unsigned"));
    else if (type == "FLOAT")
      o->check(CLI::Validator(real_check, "", "plain real"));
  }
  for (CLI::App* sub : command.get_subcommands([](CLI::App*) { return true; }))
    require_plain_numbers(*sub);
}

std::int64_t plain_integer(const std::string& text, const std::string& what) {
  std::int64_t v = 0;
  if (!whole(text, v))
    throw InputError(fmt::format("{}: {}", what, integer_check(text)));
  return v;
}

std::uint64_t plain_unsigned(const std::string& text, const std::string& what) {
  std::uint64_t v = 0;
  if (!whole(text, v))
    throw InputError(fmt::format("{}: {}", what, unsigned_check(text)));
  return v;
}

double plain_real(const std::string& text, const std::string& what) {
  double v = 0.0;
  if (!real(text, v))
    throw InputError(fmt::format("{}: {}", what, real_check(text)));
  return v;
}

} // namespace bijam::app
