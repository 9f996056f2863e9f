#include "sweeps/grid.hpp"

#include "packing/error.hpp"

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

// Range values are rounded to 12 significant digits so that 0.1 + 2 * 0.05
// comes out as 0.2, the number the user meant.
double tidy(double x) {
  return std::stod(fmt::format("{:.12g}", x));
}

double as_number(const toml::node& n, const std::string& what) {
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
    for (const auto& [k, _] : *tab)
      if (k.str() != "from" && k.str() != "to" && k.str() != "step")
        throw InputError(fmt::format(
            "grid: unknown key '{}' in range {}: allowed are from, to, step", k.str(), key));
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

std::string option_value(const toml::node& n, const std::string& key) {
  if (auto s = n.value_exact<std::string>())
    return *s;
  if (auto b = n.value_exact<bool>())
    return *b ? "true" : "false";
  if (auto i = n.value_exact<std::int64_t>())
    return std::to_string(*i);
  if (auto d = n.value_exact<double>())
    return fmt::format("{:.17g}", *d);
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
  g.hash = fnv1a_hex(text);
  bool have_delta = false;
  for (const auto& [key, node] : root) {
    const std::string k(key.str());
    if (k == "backend") {
      auto v = node.value_exact<std::string>();
      if (!v || (*v != "fire" && *v != "dem"))
        throw InputError("grid: backend must be \"fire\" or \"dem\"");
      g.backend = *v;
    } else if (k == "N") {
      auto v = node.value_exact<std::int64_t>();
      if (!v || *v < 2)
        throw InputError("grid: N must be an integer of at least 2");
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
      if (!v || *v < 1)
        throw InputError("grid: realisations must be a positive integer");
      if (!g.seeds.empty())
        throw InputError("grid: give realisations or seeds, not both");
      for (std::int64_t s = 1; s <= *v; ++s)
        g.seeds.push_back(static_cast<std::uint64_t>(s));
    } else if (k == "seeds") {
      if (!g.seeds.empty())
        throw InputError("grid: give realisations or seeds, not both");
      for (double s : number_list(node, "seeds")) {
        if (s < 0 || s != std::floor(s))
          throw InputError("grid: seeds must be non-negative integers");
        g.seeds.push_back(static_cast<std::uint64_t>(s));
      }
    } else if (k == "options") {
      const auto* tab = node.as_table();
      if (!tab)
        throw InputError("grid: [options] must be a table of bijam run options");
      for (const auto& [ok, ov] : *tab)
        g.options.emplace_back(std::string(ok.str()), option_value(ov, std::string(ok.str())));
    } else if (k == "name" || k == "description") {
      // Free text for people; kept with the grid's text.
    } else {
      throw InputError(
          fmt::format("grid: unknown key '{}': allowed are backend, N, delta, xs or fn, "
                      "realisations or seeds, options, name, description",
                      k));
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
  return g;
}

Grid load_grid(const std::string& path) {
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
                                fmt::format("{:.17g}", delta),
                                "--" + g.composition_key,
                                fmt::format("{:.17g}", composition),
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
