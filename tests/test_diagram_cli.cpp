// `bijam diagram` through the real executable: every figure from a small stored sweep, the
// emerging point of a planted diagram, and refusals that leave no report behind.
#include "sweeps/sweep_file.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;

namespace {

struct Workdir {
  fs::path path;
  Workdir() {
    static int counter = 0;
    path = fs::temp_directory_path() /
           ("bijam-diagram-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
    fs::create_directories(path);
  }
  ~Workdir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string operator/(const std::string& name) const { return (path / name).string(); }
};

int run(const std::string& args, std::string* out = nullptr, std::string* err = nullptr) {
  const std::string errfile =
      fs::temp_directory_path() / ("bijam-diagram-stderr-" + std::to_string(::getpid()));
  const std::string cmd = std::string(BIJAM_EXECUTABLE) + " " + args + " 2>" + errfile;
  FILE* p = ::popen(cmd.c_str(), "r");
  std::string text;
  char buf[4096];
  while (std::size_t n = std::fread(buf, 1, sizeof buf, p))
    text.append(buf, n);
  const int status = ::pclose(p);
  if (out)
    *out = text;
  std::ifstream e(errfile);
  std::stringstream ss;
  ss << e.rdbuf();
  if (err)
    *err = ss.str();
  fs::remove(errfile);
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

void write(const std::string& path, const std::string& text) {
  std::ofstream(path) << text;
}

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool is_png(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  char magic[8] = {};
  in.read(magic, 8);
  return in && std::string(magic + 1, 3) == "PNG";
}

// Nothing but the given names in the folder: no temporary or half-written report.
std::vector<std::string> entries(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::directory_iterator(dir))
    names.push_back(e.path().filename().string());
  std::sort(names.begin(), names.end());
  return names;
}

const char* figures[] = {"fig1a_surface",  "fig1c_map",     "fig1b_phi_vs_xs",
                         "fig2_fractions", "figS3_overlap", "figS4_furnas"};
const char* data_files[] = {"points.dat",   "surface.dat",  "slices.dat", "iso.dat",  "furnas.dat",
                            "features.dat", "emerging.dat", "values.gp",  "common.gp"};

const char* tiny_grid = R"(backend = "fire"
N = 48
delta = [0.3, 0.6, 0.9]
xs = [0.1, 0.3, 0.5]
realisations = 2
[options]
contact = "harmonic"
phi-step = 0.01
)";

bijam::SummaryValue num(double x) {
  return std::isfinite(x) ? bijam::SummaryValue(x) : bijam::SummaryValue();
}

// A table as a sweep of the paper's grid corner would give it: two transitions in every
// run for delta <= 0.25 and X_S <= 0.2, one elsewhere; one grid point whose runs failed.
void write_planted_sweep(const std::string& path) {
  std::vector<bijam::TableRow> rows;
  std::size_t task = 0;
  for (int a = 0; a < 7; ++a) {
    const double delta = 0.1 + 0.05 * a;
    for (int b = 0; b < 8; ++b) {
      const double xs = 0.05 + 0.05 * b;
      for (int seed = 1; seed <= 3; ++seed) {
        bijam::TableRow r;
        r.task = task++;
        const bool failed = a == 5 && b == 6;
        r.status = failed ? "failed" : "ok";
        const bool two = delta <= 0.25 + 1e-9 && xs <= 0.2 + 1e-9;
        const double phi1 =
            0.84 + 0.03 * std::exp(-(delta - 0.1) / 0.1) * xs + 0.0005 * seed - 0.01 * delta;
        r.values = {
            {"backend", std::string("fire")},
            {"contact", failed ? bijam::SummaryValue() : std::string("hertz")},
            {"delta", delta},
            {"xs_requested", xs},
            {"xs", failed ? bijam::SummaryValue() : num(xs)},
            {"fn", failed ? bijam::SummaryValue() : num(xs / (xs + (1 - xs) * delta * delta))},
            {"N", std::int64_t{1000}},
            {"seed", std::int64_t{seed}},
            {"transitions", std::int64_t{failed ? 0 : (two ? 2 : 1)}}};
        if (!failed) {
          r.values.emplace_back("phi_J1", phi1);
          r.values.emplace_back("phi_J2", two ? num(phi1 + 0.02) : bijam::SummaryValue());
          r.values.emplace_back("n_L1", num(0.95));
          r.values.emplace_back("n_S1", num(two ? 0.1 : 0.7));
          r.values.emplace_back("n_S2", two ? num(0.7) : bijam::SummaryValue());
          r.values.emplace_back("dn_S", two ? num(0.6) : bijam::SummaryValue());
          r.values.emplace_back("alpha1", num(1e-4));
          r.values.emplace_back("alpha2", two ? num(3e-3) : bijam::SummaryValue());
        }
        rows.push_back(std::move(r));
      }
    }
  }
  bijam::SweepHeader h;
  h.grid_text = "# planted by test_diagram_cli\nbackend = \"fire\"\nN = 1000\n"
                "delta = { from = 0.1, to = 0.4, step = 0.05 }\n"
                "xs = { from = 0.05, to = 0.4, step = 0.05 }\nrealisations = 3\n";
  h.grid_hash = "0123456789abcdef";
  h.grid_path = "planted.toml";
  h.backend = "fire";
  h.shard = "all";
  h.grid_tasks = rows.size();
  bijam::write_sweep_file(path, h, rows);
}

} // namespace

TEST_CASE("every figure of the diagram from a small stored sweep", "[diagram][cli]") {
  Workdir w;
  write(w / "g.toml", tiny_grid);
  REQUIRE(run("sweep " + (w / "g.toml") + " -o " + (w / "s.h5") + " --quiet") == 0);

  std::string out, err;
  const int status = run("diagram " + (w / "s.h5") + " -o " + (w / "report"), &out, &err);
  INFO(out << err);
  REQUIRE(status == 0);
  CHECK_THAT(out, Catch::Contains("emerging point"));
  // Its runs are stored, so the definition-sensitivity table is there.
  CHECK_THAT(err, !Catch::Contains("no definition-sensitivity table"));
  CHECK_THAT(read(w / "report/report.md"), Catch::Contains("| backbone | n_S |"));
  for (const char* f : figures) {
    INFO(f);
    const fs::path png = w.path / "report" / (std::string(f) + ".png");
    REQUIRE(fs::exists(png));
    CHECK(fs::file_size(png) > 1000);
    CHECK(is_png(png));
    CHECK(fs::file_size(w.path / "report" / (std::string(f) + ".gp")) > 0);
  }
  for (const char* f : data_files) {
    INFO(f);
    CHECK(fs::file_size(w.path / "report" / f) > 0);
  }
  const std::string report = read(w / "report/report.md");
  CHECK_THAT(report, Catch::Contains("merging point"));
  CHECK_THAT(report, Catch::Contains("Furnas"));
  CHECK_THAT(report, Catch::Contains("f_n"));
  CHECK_THAT(report, Catch::Contains("N = 48"));   // the grid file's text
  CHECK_THAT(report, Catch::Contains("bilinear")); // 3 x 3 is too few for bicubic, and says so
  for (const char* f : figures)
    CHECK_THAT(report, Catch::Contains(std::string("](") + f + ".png)"));
  // The scripts re-render where they lie, as a user restyling a figure would run them.
  CHECK(std::system(("cd " + (w / "report") + " && gnuplot fig1c_map.gp 2>/dev/null").c_str()) ==
        0);

  // A second run replaces the report; nothing temporary is left beside it.
  REQUIRE(run("diagram " + (w / "s.h5") + " -o " + (w / "report") + " --phi-mono 0.81") == 0);
  CHECK_THAT(read(w / "report/report.md"), Catch::Contains("0.1597"));
  CHECK(entries(w.path) == std::vector<std::string>{"g.toml", "report", "s.h5"});
}

TEST_CASE("the diagram of a planted sweep finds the planted emerging point", "[diagram][cli]") {
  Workdir w;
  write_planted_sweep(w / "planted.h5");
  std::string out, err;
  const int status =
      run("diagram " + (w / "planted.h5") + " -o " + (w / "r") + " --resolution 101", &out, &err);
  INFO(out << err);
  REQUIRE(status == 0);
  CHECK_THAT(out, Catch::Contains("bicubic"));
  CHECK_THAT(out, Catch::Contains("X_S* = 0.2000 +- 0.0250, delta* = 0.2500 +- 0.0250"));
  // A table without stored runs: the sensitivity table is left out, and it says why.
  CHECK_THAT(err, Catch::Contains("no definition-sensitivity table: the sweep's runs cannot be "
                                  "read"));
  const std::string report = read(w / "r/report.md");
  CHECK_THAT(report, Catch::Contains("(X_S*, delta*) = (0.2000 ± 0.0250, 0.2500 ± 0.0250)"));
  CHECK_THAT(report, Catch::Contains("(16 point(s))"));
  // The grid point whose runs all failed is filled for the surface, and the report says so.
  CHECK_THAT(report, Catch::Contains("filled harmonically"));
  CHECK_THAT(report, Catch::Contains("delta = 0.35, X_S = 0.35"));
  CHECK_THAT(report, Catch::Contains("0123456789abcdef"));

  // Fig. 2c draws n_S2 - n_S1 as flat cells of the measured values (0.6 in the planted
  // region, 0 outside, none for the failed point), never a value between them.
  std::istringstream cells(read(w / "r/cells.dat"));
  std::size_t region = 0, outside = 0, absent = 0;
  for (std::string line; std::getline(cells, line);) {
    if (line.empty() || line[0] == '#')
      continue;
    std::istringstream row(line);
    std::string delta, xs, fn, dn;
    row >> delta >> xs >> fn >> dn;
    INFO(line);
    if (dn == "NaN")
      ++absent;
    else if (std::stod(dn) == 0.6)
      ++region;
    else {
      CHECK(std::stod(dn) == 0.0);
      ++outside;
    }
  }
  // Every cell is written as its four corners: 16 region points, 39 others, 1 failed.
  CHECK(region == 4 * 16);
  CHECK(outside == 4 * 39);
  CHECK(absent == 4 * 1);
  const std::string fig2 = read(w / "r/fig2_fractions.gp");
  CHECK_THAT(fig2, Catch::Contains("splot 'cells.dat' using 2:1:4 with pm3d"));
  CHECK_THAT(fig2, !Catch::Contains("using 2:1:7"));
  // Fig. 1b: one colour per size ratio, no continuous palette; labels kept inside.
  const std::string fig1b = read(w / "r/fig1b_phi_vs_xs.gp");
  CHECK_THAT(fig1b, Catch::Contains("lc rgb colour(k)"));
  CHECK_THAT(fig1b, !Catch::Contains("palette"));
  CHECK_THAT(read(w / "r/values.gp"),
             Catch::Contains("deltas = \"0.1 0.15 0.2 0.25 0.3 0.35 0.4\""));
}

TEST_CASE("bad diagram input is refused and leaves no report", "[diagram][cli]") {
  Workdir w;
  write(w / "g.toml", tiny_grid);
  write(w / "notes.txt", "not a sweep\n");
  std::string err;

  CHECK(run("diagram " + (w / "absent.h5") + " -o " + (w / "r"), nullptr, &err) == 2);
  CHECK_THAT(err, Catch::Contains("does not exist"));
  CHECK_FALSE(fs::exists(w / "r"));
  for (const char* f : {"notes.txt", "g.toml"}) {
    INFO(f);
    CHECK(run("diagram " + (w / f) + " -o " + (w / "r"), nullptr, &err) == 2);
    CHECK_THAT(err, Catch::Contains("not a bijam sweep file"));
    CHECK_FALSE(fs::exists(w / "r"));
  }
  // One line on stderr, as for every refusal.
  CHECK(std::count(err.begin(), err.end(), '\n') == 1);

  write_planted_sweep(w / "planted.h5");
  const std::string sweep = w / "planted.h5";
  const std::string quick = " --resolution 41";
  CHECK(run("diagram " + sweep + " -o " + (w / "r") + " --phi-mono 1.5", nullptr, &err) == 2);
  CHECK_FALSE(fs::exists(w / "r"));

  // gnuplot missing, and gnuplot failing on a script.
  CHECK(run("diagram " + sweep + " -o " + (w / "r") + " --gnuplot " + (w / "no-gnuplot") + quick,
            nullptr, &err) == 2);
  CHECK_THAT(err, Catch::Contains("gnuplot"));
  CHECK_FALSE(fs::exists(w / "r"));
  const std::string fake = w / "fake-gnuplot";
  write(fake, "#!/bin/sh\nif [ \"$1\" = --version ]; then echo 'gnuplot 0.0'; exit 0; fi\n"
              "echo \"line 3: unknown command\" >&2\nexit 1\n");
  ::chmod(fake.c_str(), 0755);
  // Not bad input but a failure of the figure runner: exit status 1, gnuplot's own message.
  CHECK(run("diagram " + sweep + " -o " + (w / "r2") + " --gnuplot " + fake + quick, nullptr,
            &err) == 1);
  CHECK_THAT(err, Catch::Contains("gnuplot failed on"));
  CHECK_THAT(err, Catch::Contains("unknown command"));
  CHECK_FALSE(fs::exists(w / "r2"));
  // A report's parent folder must exist, as every output's.
  CHECK(run("diagram " + sweep + " -o " + (w / "nested/r") + quick, nullptr, &err) == 2);
  CHECK_THAT(err, Catch::Contains("does not exist"));
  CHECK_FALSE(fs::exists(w / "nested"));

  // A failure over an earlier report leaves that report as it was.
  REQUIRE(run("diagram " + sweep + " -o " + (w / "r") + quick) == 0);
  const std::string before = read(w / "r/report.md");
  CHECK(run("diagram " + sweep + " -o " + (w / "r") + " --gnuplot " + fake + quick) == 1);
  CHECK(read(w / "r/report.md") == before);
  CHECK(fs::exists(w / "r/fig1c_map.png"));

  // A folder that is not a diagram report is never overwritten.
  fs::create_directories(w / "mine");
  write(w / "mine/thesis.tex", "keep me\n");
  CHECK(run("diagram " + sweep + " -o " + (w / "mine") + quick, nullptr, &err) == 2);
  CHECK_THAT(err, Catch::Contains("not a report of this kind"));
  CHECK(read(w / "mine/thesis.tex") == "keep me\n");
  CHECK(entries(w / "mine") == std::vector<std::string>{"thesis.tex"});

  CHECK(entries(w.path) ==
        std::vector<std::string>{"fake-gnuplot", "g.toml", "mine", "notes.txt", "planted.h5", "r"});
}

TEST_CASE("table --average: one run has no spread to print", "[diagram][cli]") {
  // Two grid points: delta 0.3 with seeds 1 and 2, delta 0.6 with seed 1 only.
  std::vector<bijam::TableRow> rows;
  const double points[][3] = {{0.3, 1, 0.851}, {0.3, 2, 0.853}, {0.6, 1, 0.847}};
  for (const auto& [delta, seed, phi] : points) {
    bijam::TableRow r;
    r.task = rows.size();
    r.status = "ok";
    r.values = {{"backend", std::string("fire")},
                {"contact", std::string("hertz")},
                {"delta", delta},
                {"xs_requested", 0.2},
                {"xs", 0.2},
                {"fn", 0.5},
                {"N", std::int64_t{64}},
                {"seed", static_cast<std::uint64_t>(seed)},
                {"transitions", std::int64_t{1}},
                {"phi_J1", phi}};
    rows.push_back(std::move(r));
  }
  bijam::SweepHeader h;
  h.grid_text = "# planted by test_diagram_cli\n";
  h.grid_hash = "0123456789abcdef";
  h.grid_path = "planted.toml";
  h.backend = "fire";
  h.shard = "all";
  h.grid_tasks = rows.size();
  Workdir w;
  bijam::write_sweep_file(w / "two.h5", h, rows);
  std::string csv;
  REQUIRE(run("table " + (w / "two.h5") + " --average --csv", &csv) == 0);
  INFO(csv);
  std::istringstream lines(csv);
  std::string header, two_runs, one_run;
  std::getline(lines, header);
  std::getline(lines, two_runs);
  std::getline(lines, one_run);
  CHECK_THAT(header, Catch::StartsWith("backend,contact,N,delta,xs,fn,runs,failed,two,phi_J1,"
                                       "phi_J1_std,"));
  CHECK_THAT(two_runs, Catch::Contains(",2,0,0,0.852,0.00141"));
  CHECK_THAT(one_run, Catch::Contains(",1,0,0,0.847,,"));
  std::string json;
  REQUIRE(run("table " + (w / "two.h5") + " --average --json", &json) == 0);
  CHECK_THAT(json, Catch::Contains("\"std\":null"));
}
