#include "sweeps/grid.hpp"

#include "backends/backend_registry.hpp"
#include "io/input_file.hpp"
#include "packing/composition.hpp"
#include "packing/error.hpp"
#include "packing/named_registry.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <sstream>
#include <toml++/toml.h>

namespace bijam {

std::string fnv1a_hex(const std::string& text) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : text) {
    h ^= c;
    h *= 0x100000001b3ULL;
  }
  return fmt::format("{:016x}", h);
}

namespace {

// A range is a table of from, to and step; anything else in it is a typing mistake.
void check_range_keys(const toml::table& range, const std::string& key) {
  for (const auto& [k, _] : range)
    if (k.str() != "from" && k.str() != "to" && k.str() != "step")
      throw InputError("grid: " +
                       unknown_name_message("key in range " + key, k.str(), "from, to or step"));
}

// Range values are rounded to 12 significant digits so that 0.1 + 2 * 0.05
// comes out as 0.2, the number the user meant.
double tidy(double x) {
  return std::stod(fmt::format("{:.12g}", x));
}

double as_number(const toml::node& n, const std::string& what) {
  // 0x1, 0o1 and 0b1 are TOML integers too, but nobody writes a size ratio that way.
  if (const auto* i = n.as_integer();
      i &&
      (i->flags() & (toml::value_flags::format_as_hexadecimal | toml::value_flags::format_as_octal |
                     toml::value_flags::format_as_binary)) != toml::value_flags::none)
    throw InputError(fmt::format("grid: {} must be a decimal number, not {}", what, **i));
  if (auto v = n.value<double>())
    return *v;
  throw InputError(fmt::format("grid: {} must be a number", what));
}

std::vector<double> number_list(const toml::node& n, const std::string& key) {
  std::vector<double> out;
  if (n.is_number()) {
    out.push_back(as_number(n, key));
  } else if (const auto* arr = n.as_array()) {
    for (const auto& e : *arr)
      out.push_back(as_number(e, key + " entries"));
  } else if (const auto* tab = n.as_table()) {
    check_range_keys(*tab, key);
    const auto* from = tab->get("from");
    const auto* to = tab->get("to");
    const auto* step = tab->get("step");
    if (!from || !to || !step)
      throw InputError(fmt::format("grid: range {} needs from, to and step", key));
    const double a = as_number(*from, key + ".from");
    const double b = as_number(*to, key + ".to");
    const double s = as_number(*step, key + ".step");
    if (!(s > 0.0) || !(b >= a))
      throw InputError(fmt::format("grid: range {} needs step > 0 and to >= from", key));
    const auto count = static_cast<long>(std::floor((b - a) / s + 1e-9));
    if (count > 100000)
      throw InputError(fmt::format("grid: range {} has more than 100000 values", key));
    for (long k = 0; k <= count; ++k)
      out.push_back(tidy(a + static_cast<double>(k) * s));
  } else {
    throw InputError(
        fmt::format("grid: {} must be a number, a list or a range {{from, to, step}}", key));
  }
  if (out.empty())
    throw InputError(fmt::format("grid: {} is empty", key));
  return out;
}

// A seed exactly as written: a TOML integer, or a quoted decimal string for one
// beyond 2^63 - 1 (TOML integers are signed 64-bit); never a float, which would
// round (1e30, inf) to some other seed.
std::uint64_t seed_value(const toml::node& n) {
  if (auto i = n.value_exact<std::int64_t>()) {
    if (*i < 0)
      throw InputError(fmt::format("grid: seed {} is negative: seeds are whole numbers from 0 to "
                                   "2^64 - 1",
                                   *i));
    return static_cast<std::uint64_t>(*i);
  }
  if (auto t = n.value_exact<std::string>()) {
    std::uint64_t v = 0;
    const char* end = t->data() + t->size();
    const auto [ptr, ec] = std::from_chars(t->data(), end, v);
    if (!t->empty() && ec == std::errc() && ptr == end)
      return v;
  }
  throw InputError("grid: seeds must be whole numbers from 0 to 2^64 - 1, written as integers "
                   "(or as quoted decimal strings beyond 2^63 - 1), not floats");
}

std::vector<std::uint64_t> seed_list(const toml::node& n) {
  std::vector<std::uint64_t> out;
  if (const auto* arr = n.as_array()) {
    for (const auto& e : *arr)
      out.push_back(seed_value(e));
  } else if (const auto* tab = n.as_table()) {
    check_range_keys(*tab, "seeds");
    const auto *from = tab->get("from"), *to = tab->get("to"), *step = tab->get("step");
    if (!from || !to)
      throw InputError("grid: range seeds needs from and to (and optionally step)");
    const std::uint64_t a = seed_value(*from), b = seed_value(*to);
    const std::uint64_t s = step ? seed_value(*step) : 1;
    if (s == 0 || b < a)
      throw InputError("grid: range seeds needs step >= 1 and to >= from");
    if ((b - a) / s >= max_grid_tasks)
      throw InputError(fmt::format("grid: range seeds has more than {} values", max_grid_tasks));
    for (std::uint64_t v = a;; v += s) {
      out.push_back(v);
      if (b - v < s)
        break;
    }
  } else {
    out.push_back(seed_value(n));
  }
  if (out.empty())
    throw InputError("grid: seeds is empty");
  return out;
}

// Two equal entries would run one packing twice and count it twice in --average.
template <class T> void refuse_repeats(const std::vector<T>& values, const std::string& key) {
  std::vector<T> sorted = values;
  std::sort(sorted.begin(), sorted.end());
  const auto twice = std::adjacent_find(sorted.begin(), sorted.end());
  if (twice != sorted.end())
    throw InputError(fmt::format("grid: {} names {} twice: give every value once", key, *twice));
}

// What the grid asks for, whatever its comments, spacing or key order: two files
// that run the same packings hash the same, so their shards merge.
std::string canonical_grid(const Grid& g) {
  std::string s = fmt::format("backend={};N={};delta=", g.backend, g.n);
  for (double d : g.deltas)
    s += fmt::format("{},", d);
  s += fmt::format(";{}=", g.composition_key);
  for (double c : g.compositions)
    s += fmt::format("{},", c);
  s += ";seeds=";
  for (std::uint64_t v : g.seeds)
    s += fmt::format("{},", v);
  s += ";options=";
  for (const auto& [k, v] : g.options)
    s += fmt::format("{}={};", k, v);
  return s;
}

std::string option_value(const toml::node& n, const std::string& key) {
  if (auto s = n.value_exact<std::string>()) {
    // A number in quotes is a typo for the number: every run option that takes a number takes
    // it bare, and text options (contact, damping, ...) never look like numbers.
    double x = 0.0;
    const auto [end, ec] = std::from_chars(s->data(), s->data() + s->size(), x);
    if (!s->empty() && ec == std::errc() && end == s->data() + s->size())
      throw InputError(fmt::format("grid: option '{}' = \"{}\" is a number in quotes: write it "
                                   "bare ({} = {})",
                                   key, *s, key, *s));
    return *s;
  }
  if (auto b = n.value_exact<bool>())
    return *b ? "true" : "false";
  if (auto i = n.value_exact<std::int64_t>())
    return std::to_string(*i);
  if (auto d = n.value_exact<double>()) {
    if (!std::isfinite(*d))
      throw InputError(fmt::format("grid: option '{}' = {} is not a finite number", key, *d));
    return fmt::format("{}", *d); // the shortest text that reads back as the same double
  }
  throw InputError(fmt::format("grid: option '{}' must be a string, number or boolean", key));
}

} // namespace

Grid parse_grid(const std::string& text, const std::string& path) {
  toml::table root;
  try {
    root = toml::parse(text, path);
  } catch (const toml::parse_error& e) {
    const auto& where = e.source().begin;
    throw InputError(fmt::format("grid {} does not parse (line {}, column {}): {}", path,
                                 where.line, where.column, e.description()));
  }
  Grid g;
  g.path = path;
  g.text = text;
  bool have_delta = false;
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k == "backend") {
      auto v = node.value_exact<std::string>();
      if (!v)
        throw InputError("grid: backend must be a string naming a backend");
      try {
        g.backend = find_backend(*v).name;
      } catch (const InputError& e) {
        throw InputError(fmt::format("grid: {}", e.what()));
      }
    } else if (k == "N") {
      auto v = node.value_exact<std::int64_t>();
      if (!v || *v < 2 || *v > static_cast<std::int64_t>(max_disks))
        throw InputError(fmt::format("grid: N must be an integer from 2 to {}", max_disks));
      g.n = static_cast<std::size_t>(*v);
    } else if (k == "delta") {
      g.deltas = number_list(node, "delta");
      have_delta = true;
    } else if (k == "xs" || k == "fn") {
      if (!g.compositions.empty())
        throw InputError("grid: give exactly one of xs and fn");
      g.composition_key = k;
      g.compositions = number_list(node, k);
    } else if (k == "realisations" || k == "realizations") {
      auto v = node.value_exact<std::int64_t>();
      if (!v || *v < 1 || *v > static_cast<std::int64_t>(max_grid_tasks))
        throw InputError(
            fmt::format("grid: realisations must be an integer from 1 to {}", max_grid_tasks));
      if (!g.seeds.empty())
        throw InputError("grid: give realisations or seeds, not both");
      for (std::int64_t s = 1; s <= *v; ++s)
        g.seeds.push_back(static_cast<std::uint64_t>(s));
    } else if (k == "seeds") {
      if (!g.seeds.empty())
        throw InputError("grid: give realisations or seeds, not both");
      g.seeds = seed_list(node);
    } else if (k == "options") {
      const auto* tab = node.as_table();
      if (!tab)
        throw InputError("grid: [options] must be a table of bijam run options");
      for (const auto& [ok, ov] : *tab)
        g.options.emplace_back(std::string(ok.str()), option_value(ov, std::string(ok.str())));
    } else if (k == "name" || k == "description") {
      // Free text for people; kept with the grid's text.
      if (!node.is_string())
        throw InputError(fmt::format("grid: {} must be a string (in quotes)", k));
    } else {
      throw InputError("grid: " + unknown_name_message("key", k,
                                                       "backend, N, delta, xs or fn, realisations "
                                                       "or seeds, options, name or description"));
    }
  }
  if (!have_delta)
    throw InputError("grid: delta is missing");
  if (g.compositions.empty())
    throw InputError("grid: one of xs or fn is missing");
  if (g.seeds.empty())
    g.seeds.push_back(1);
  for (double d : g.deltas)
    if (!(d > 0.0 && d <= 1.0))
      throw InputError(fmt::format("grid: delta = {} is outside (0, 1]", d));
  for (double c : g.compositions)
    if (!(c >= 0.0 && c <= 1.0))
      throw InputError(fmt::format("grid: {} = {} is outside [0, 1]", g.composition_key, c));
  refuse_repeats(g.deltas, "delta");
  refuse_repeats(g.compositions, g.composition_key);
  refuse_repeats(g.seeds, "seeds");
  const double tasks = static_cast<double>(g.deltas.size()) *
                       static_cast<double>(g.compositions.size()) *
                       static_cast<double>(g.seeds.size());
  if (tasks > static_cast<double>(max_grid_tasks))
    throw InputError(fmt::format("grid: {} x {} x {} = {:.0f} tasks; a grid holds at most {} "
                                 "(split it into several grid files)",
                                 g.deltas.size(), g.compositions.size(), g.seeds.size(), tasks,
                                 max_grid_tasks));
  g.hash = fnv1a_hex(canonical_grid(g));
  return g;
}

Grid load_grid(const std::string& path) {
  require_regular_file(path, "grid file");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw InputError(fmt::format("cannot read grid file {}", path));
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_grid(ss.str(), path);
}

std::vector<Task> grid_tasks(const Grid& g) {
  std::vector<Task> out;
  for (double d : g.deltas)
    for (double c : g.compositions)
      for (std::uint64_t s : g.seeds)
        out.push_back(Task{out.size(), d, c, s});
  return out;
}

std::vector<std::string> Task::run_arguments(const Grid& g) const {
  std::vector<std::string> a = {"--backend",
                                g.backend,
                                "--delta",
                                fmt::format("{}", delta),
                                "--" + g.composition_key,
                                fmt::format("{}", composition),
                                "-N",
                                std::to_string(g.n),
                                "--seed",
                                std::to_string(seed)};
  for (const auto& [k, v] : g.options) {
    a.push_back("--" + k);
    a.push_back(v);
  }
  return a;
}

} // namespace bijam
