#include "sweeps/table_average.hpp"

#include <array>
#include <cmath>
#include <map>
#include <tuple>

namespace bijam {

namespace {

struct Accumulator {
  std::vector<double> values;
  void add(double x) {
    if (std::isfinite(x))
      values.push_back(x);
  }
  PointAverage::Stat stat() const {
    PointAverage::Stat s;
    s.count = values.size();
    if (values.empty())
      return s;
    for (double v : values)
      s.mean += v;
    s.mean /= static_cast<double>(values.size());
    if (values.size() > 1) {
      double ss = 0.0;
      for (double v : values)
        ss += (v - s.mean) * (v - s.mean);
      s.std = std::sqrt(ss / static_cast<double>(values.size() - 1));
    }
    return s;
  }
};

} // namespace

std::vector<PointAverage> average_over_realisations(const std::vector<TableRow>& rows) {
  using Key = std::tuple<std::string, std::string, double, double, double>;
  std::map<Key, std::size_t> index;
  std::vector<PointAverage> out;
  std::vector<std::array<Accumulator, 8>> acc;
  for (const TableRow& r : rows) {
    const double composition =
        std::isfinite(r.number("xs_requested")) ? r.number("xs_requested") : r.number("fn");
    const Key key{r.text("backend"), r.text("contact"), r.number("N"), r.number("delta"),
                  composition};
    auto it = index.find(key);
    if (it == index.end()) {
      it = index.emplace(key, out.size()).first;
      PointAverage p;
      p.backend = r.text("backend");
      p.contact = r.text("contact");
      p.delta = r.number("delta");
      p.xs_requested = composition;
      p.n = static_cast<std::size_t>(std::max(0.0, r.number("N")));
      out.push_back(p);
      acc.emplace_back();
    }
    PointAverage& p = out[it->second];
    auto& a = acc[it->second];
    if (r.status == "failed") {
      ++p.failed;
      continue;
    }
    ++p.runs;
    p.xs = r.number("xs");
    p.fn = r.number("fn");
    const bool two = r.number("transitions") == 2.0;
    p.two += two;
    a[0].add(r.number("phi_J1"));
    a[2].add(r.number("n_L1"));
    a[3].add(r.number("n_S1"));
    a[6].add(r.number("alpha1"));
    if (two) {
      a[1].add(r.number("phi_J2"));
      a[4].add(r.number("n_S2"));
      a[5].add(r.number("dn_S"));
      a[7].add(r.number("alpha2"));
    }
  }
  for (std::size_t k = 0; k < out.size(); ++k) {
    auto& a = acc[k];
    out[k].phi_j1 = a[0].stat();
    out[k].phi_j2 = a[1].stat();
    out[k].n_l1 = a[2].stat();
    out[k].n_s1 = a[3].stat();
    out[k].n_s2 = a[4].stat();
    out[k].dn_s = a[5].stat();
    out[k].alpha1 = a[6].stat();
    out[k].alpha2 = a[7].stat();
  }
  return out;
}

} // namespace bijam
