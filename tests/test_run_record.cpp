#include "io/atomic_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/run_record.hpp"
#include "packing/error.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

using namespace bijam;
namespace fs = std::filesystem;

namespace {

// A scratch directory per test case, removed with everything in it.
struct TempDir {
  fs::path path;
  TempDir() {
    path = fs::temp_directory_path() / ("bijam_test_run_record_" + std::to_string(::getpid()) +
                                        "_" + std::to_string(counter()++));
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::string file(const std::string& name) const { return (path / name).string(); }
  static int& counter() {
    static int n = 0;
    return n;
  }
};

// Values chosen so that no field equals its default and doubles use all 53 bits.
StateObservables observables(double seed) {
  StateObservables s;
  s.phi = 0.84 + seed * 1e-3 + 1e-17 * 3;
  s.pressure = 1.0 / 3.0 * seed;
  s.energy_per_particle = 1e-17 * seed;
  s.kinetic_per_particle = 2.5e-30 * seed;
  s.z_mean = 3.9 + seed / 7.0;
  s.z_backbone = 4.1 + seed / 11.0;
  s.n_large = 0.97 - seed / 13.0;
  s.n_small = 0.12 + seed / 17.0;
  s.n_large_of_all = 0.6 - seed / 19.0;
  s.n_small_of_all = 0.05 + seed / 23.0;
  s.mean_overlap = 1.234567890123e-6 * seed;
  s.max_overlap = std::nextafter(1e-4 * seed, 1.0);
  s.rattler_fraction = 0.031 * seed;
  s.contacts = static_cast<std::size_t>(1000 + seed * 10);
  s.converged = static_cast<int>(seed) % 2 == 0;
  s.bisection = static_cast<int>(seed) % 3 == 0;
  return s;
}

FullState full_state(std::size_t n, double seed) {
  FullState s;
  s.observables = observables(seed);
  s.packing.box = 17.0 + seed / 3.0;
  for (std::size_t k = 0; k < n; ++k) {
    s.packing.pos.push_back(0.1 * k + seed / 7.0);
    s.packing.pos.push_back(-0.2 * k + 1.0 / 3.0);
    const bool small = k % 3 == 0;
    s.packing.radius.push_back(small ? 0.5 * 0.714285714 : 0.5);
    s.packing.species.push_back(small ? Species::Small : Species::Large);
    s.z.push_back(static_cast<int>(k % 7));
    s.cls.push_back(static_cast<ParticleClass>(k % 3));
  }
  return s;
}

RunResult synthetic_result() {
  RunResult r;
  r.backend = "fire";
  r.contact = "harmonic";
  r.minimiser = "lbfgs";
  r.seed = std::numeric_limits<std::uint64_t>::max() - 5; // beyond int64 on purpose
  r.composition.delta = 0.714285714;
  r.composition.n_large = 32;
  r.composition.n_small = 32;
  r.composition.xs_requested = 1.0 / 3.0;
  r.composition.xs = 0.337837837837;
  r.composition.fn = 0.5;
  r.parameters.set("zeta", 1.5);
  r.parameters.set("alpha_flag", true);
  r.parameters.set("off_flag", false);
  r.parameters.set("count", std::int64_t{-42});
  r.parameters.set("big", std::numeric_limits<std::int64_t>::max());
  r.parameters.set("name", std::string("paper"));
  r.parameters.set("empty", std::string());
  r.parameters.set("utf8", std::string("\xce\xb4 = r_S / r_L"));
  r.parameters.set("tiny", 1e-300);
  Trace comp{"compression", {}};
  for (int k = 0; k < 5; ++k)
    comp.states.push_back(observables(k));
  Trace decomp{"decompression", {}};
  for (int k = 0; k < 7; ++k)
    decomp.states.push_back(observables(10 - k));
  Trace empty{"bisection", {}};
  // Not in alphabetical order: the file must keep the order they came in.
  r.traces = {decomp, comp, empty};
  r.transitions.count = 2;
  r.transitions.phi_j1 = 0.8421234567890123;
  r.transitions.index_j1 = 6;
  r.transitions.phi_j2 = 0.8512345678901234;
  r.transitions.index_j2 = 3;
  r.state_j1 = full_state(10, 1.0);
  r.state_j2 = full_state(10, 2.0);
  r.wall_seconds = 12.345678901234;
  r.force_evaluations = 123456789012ULL;
  r.minimisations = 812;
  r.steps = 0;
  r.converged = false;
  r.warnings = {"3 of 812 minimisations did not converge", "second warning"};
  return r;
}

void require_equal(const StateObservables& a, const StateObservables& b) {
  CHECK(a.phi == b.phi);
  CHECK(a.pressure == b.pressure);
  CHECK(a.energy_per_particle == b.energy_per_particle);
  CHECK(a.kinetic_per_particle == b.kinetic_per_particle);
  CHECK(a.z_mean == b.z_mean);
  CHECK(a.z_backbone == b.z_backbone);
  CHECK(a.n_large == b.n_large);
  CHECK(a.n_small == b.n_small);
  CHECK(a.n_large_of_all == b.n_large_of_all);
  CHECK(a.n_small_of_all == b.n_small_of_all);
  CHECK(a.mean_overlap == b.mean_overlap);
  CHECK(a.max_overlap == b.max_overlap);
  CHECK(a.rattler_fraction == b.rattler_fraction);
  CHECK(a.contacts == b.contacts);
  CHECK(a.converged == b.converged);
  CHECK(a.bisection == b.bisection);
}

void require_equal(const FullState& a, const FullState& b) {
  require_equal(a.observables, b.observables);
  CHECK(a.packing.box == b.packing.box);
  CHECK(a.packing.pos == b.packing.pos);
  CHECK(a.packing.radius == b.packing.radius);
  CHECK(a.packing.species == b.packing.species);
  CHECK(a.z == b.z);
  CHECK(a.cls == b.cls);
}

void require_equal(const RunResult& a, const RunResult& b) {
  CHECK(a.backend == b.backend);
  CHECK(a.contact == b.contact);
  CHECK(a.minimiser == b.minimiser);
  CHECK(a.seed == b.seed);
  CHECK(a.composition.delta == b.composition.delta);
  CHECK(a.composition.n_large == b.composition.n_large);
  CHECK(a.composition.n_small == b.composition.n_small);
  CHECK(a.composition.xs_requested == b.composition.xs_requested);
  CHECK(a.composition.xs == b.composition.xs);
  CHECK(a.composition.fn == b.composition.fn);
  REQUIRE(a.parameters.values.size() == b.parameters.values.size());
  for (std::size_t k = 0; k < a.parameters.values.size(); ++k) {
    INFO("parameter " << a.parameters.values[k].first);
    CHECK(a.parameters.values[k].first == b.parameters.values[k].first);
    CHECK(a.parameters.values[k].second == b.parameters.values[k].second);
  }
  REQUIRE(a.traces.size() == b.traces.size());
  for (std::size_t t = 0; t < a.traces.size(); ++t) {
    CHECK(a.traces[t].branch == b.traces[t].branch);
    REQUIRE(a.traces[t].states.size() == b.traces[t].states.size());
    for (std::size_t k = 0; k < a.traces[t].states.size(); ++k)
      require_equal(a.traces[t].states[k], b.traces[t].states[k]);
  }
  CHECK(a.transitions.count == b.transitions.count);
  CHECK(a.transitions.phi_j1 == b.transitions.phi_j1);
  CHECK(a.transitions.phi_j2 == b.transitions.phi_j2);
  CHECK(a.transitions.index_j1 == b.transitions.index_j1);
  CHECK(a.transitions.index_j2 == b.transitions.index_j2);
  REQUIRE(a.state_j1.has_value() == b.state_j1.has_value());
  if (a.state_j1)
    require_equal(*a.state_j1, *b.state_j1);
  REQUIRE(a.state_j2.has_value() == b.state_j2.has_value());
  if (a.state_j2)
    require_equal(*a.state_j2, *b.state_j2);
  CHECK(a.wall_seconds == b.wall_seconds);
  CHECK(a.force_evaluations == b.force_evaluations);
  CHECK(a.minimisations == b.minimisations);
  CHECK(a.steps == b.steps);
  CHECK(a.converged == b.converged);
  CHECK(a.warnings == b.warnings);
}

const SummaryValue* find(const Summary& s, const std::string& key) {
  for (const auto& kv : s)
    if (kv.first == key)
      return &kv.second;
  return nullptr;
}

} // namespace

TEST_CASE("a run result survives a round trip through its HDF5 file exactly", "[run_record]") {
  TempDir dir;
  const std::string path = dir.file("run.h5");
  const RunResult original = synthetic_result();
  write_run_file(path, original);
  REQUIRE(fs::exists(path));
  CHECK_FALSE(fs::exists(temporary_path(path)));
  const RunResult back = read_run_file(path);
  require_equal(original, back);

  SECTION("the root carries provenance and the result group the summary") {
    const hdf5::File f = hdf5::File::open(path);
    CHECK(f.get_string("program") == "bijam");
    CHECK(f.get_int64("schema") == result_schema);
    CHECK_FALSE(f.has_attribute("schema_version"));
    CHECK(f.has_attribute("wall_s"));
    CHECK_FALSE(f.has_attribute("wall_seconds"));
    CHECK(f.get_uint64("seed") == original.seed);
    CHECK(f.get_int64("N") == 64);
    CHECK(f.attribute_kind("converged") == hdf5::AttributeKind::Bool);
    const hdf5::Group result = f.open_group("result");
    CHECK(result.get_double("phi_J2") == *original.transitions.phi_j2);
    // Every scalar of the summary has its units under its name.
    const hdf5::Group units = result.open_group("units");
    CHECK(units.get_string("P1") == "F_0/d_L");
    CHECK(units.get_string("phi_J1") == "1");
    CHECK(units.get_string("wall_s") == "s");
    CHECK(result.get_string("minimiser") == "lbfgs");
    const hdf5::Group states = f.open_group("states").open_group("J1");
    const hdf5::Matrix pos = states.read_matrix("positions");
    CHECK(pos.rows == 10);
    CHECK(pos.cols == 2);
  }
}

TEST_CASE("a schema 2 file is read under its own names", "[run_record]") {
  // Written by bijam before schema 3 renamed the observables (delta 0.3, X_S 0.2,
  // N = 32, seed 1, --above-points 3).
  const std::string old = std::string(BIJAM_SOURCE_DIR) + "/tests/data/schema2_run.h5";
  const hdf5::File f = hdf5::File::open(old);
  REQUIRE(f.get_int64("schema_version") == 2);
  const RunResult r = read_run_file(old);
  REQUIRE(r.state_j1);
  const hdf5::Group j1 = f.open_group("states").open_group("J1");
  CHECK(r.state_j1->observables.pressure == j1.get_double("pressure"));
  CHECK(r.state_j1->observables.mean_overlap == j1.get_double("mean_overlap"));
  const std::vector<std::int64_t> z = j1.read_int64s("z");
  REQUIRE(r.state_j1->z.size() == z.size());
  for (std::size_t k = 0; k < z.size(); ++k)
    CHECK(r.state_j1->z[k] == z[k]);
  const Trace* d = r.trace("decompression");
  REQUIRE(d);
  const hdf5::Group column = f.open_group("traces").open_group("decompression");
  const std::vector<double> n_small = column.read_doubles("n_small");
  REQUIRE(d->states.size() == n_small.size());
  for (std::size_t k = 0; k < n_small.size(); ++k) {
    CHECK(d->states[k].n_small == n_small[k]);
    CHECK_FALSE(d->states[k].bisection); // not recorded before schema 3
  }
  // The summary is recomputed from what was read: the same as the file's /result.
  const hdf5::Group result = f.open_group("result");
  for (const auto& [key, value] : run_summary(r))
    if (value && std::holds_alternative<double>(*value) && result.has_attribute(key) &&
        key != "wall_s")
      CHECK(std::get<double>(*value) == result.get_double(key));
}

TEST_CASE("a result with one transition and no states keeps phi_J2 absent", "[run_record]") {
  TempDir dir;
  const std::string path = dir.file("one.h5");
  RunResult r = synthetic_result();
  r.backend = "dem";
  r.minimiser.clear();
  r.transitions.count = 1;
  r.transitions.phi_j2.reset();
  r.transitions.index_j2.reset();
  r.state_j2.reset();
  r.warnings.clear();
  r.parameters.values.clear();
  r.traces.clear();
  write_run_file(path, r);
  const RunResult back = read_run_file(path);
  require_equal(r, back);
  const hdf5::File f = hdf5::File::open(path);
  const hdf5::Group t = f.open_group("transitions");
  CHECK_FALSE(t.has_attribute("phi_J2"));
  CHECK_FALSE(t.get_bool("has_phi_J2"));
  CHECK_FALSE(f.open_group("result").has_attribute("phi_J2"));
  CHECK_FALSE(f.open_group("states").has("J2"));
}

TEST_CASE("the flat summary has the documented keys and nulls", "[run_record]") {
  RunResult r = synthetic_result();
  const Summary two = run_summary(r);
  for (const char* key :
       {"backend",      "contact", "minimiser", "delta",        "xs",
        "fn",           "N",       "N_L",       "N_S",          "seed",
        "transitions",  "phi_J1",  "phi_J2",    "n_L1",         "n_S1",
        "n_L2",         "n_S2",    "alpha1",    "alpha2",       "Z1",
        "P1",           "wall_s",  "converged", "xs_requested", "force_evaluations",
        "minimisations"}) {
    INFO(key);
    CHECK(find(two, key) != nullptr);
  }
  CHECK(std::get<double>(**find(two, "phi_J2")) == *r.transitions.phi_j2);
  CHECK(std::get<double>(**find(two, "n_S2")) == r.state_j2->observables.n_small);
  CHECK(std::get<double>(**find(two, "alpha1")) == r.state_j1->observables.mean_overlap);
  CHECK(std::get<bool>(**find(two, "converged")) == false);

  r.backend = "dem";
  r.minimiser.clear();
  r.transitions.count = 1;
  r.transitions.phi_j2.reset();
  r.state_j2.reset();
  r.state_j1->observables.pressure = std::nan("");
  const Summary one = run_summary(r);
  CHECK_FALSE(find(one, "minimiser")->has_value());
  CHECK_FALSE(find(one, "phi_J2")->has_value());
  CHECK_FALSE(find(one, "n_L2")->has_value());
  CHECK_FALSE(find(one, "P1")->has_value()); // NaN becomes null, never a number
  CHECK(find(one, "phi_J1")->has_value());

  r.transitions.count = 0;
  const Summary none = run_summary(r);
  CHECK_FALSE(find(none, "phi_J1")->has_value());
  CHECK_FALSE(find(none, "n_L1")->has_value());
}

TEST_CASE("files that are not bijam results are rejected with InputError", "[run_record]") {
  TempDir dir;

  const std::string missing = dir.file("missing.h5");
  CHECK_THROWS_AS(read_run_file(missing), InputError);

  const std::string text = dir.file("text.h5");
  std::ofstream(text) << "this is not HDF5\n";
  CHECK_THROWS_WITH(read_run_file(text), Catch::Contains("is not a bijam result file"));
  CHECK_THROWS_AS(read_run_file(text), InputError);

  const std::string other = dir.file("other.h5");
  {
    hdf5::File f = hdf5::File::create(other);
    f.set_string("program", "someone-else");
    f.write_doubles("x", {1.0, 2.0});
    f.close();
  }
  CHECK_THROWS_WITH(read_run_file(other), Catch::Contains("is not a bijam result file"));
  CHECK_THROWS_AS(read_run_file(other), InputError);

  const std::string bare = dir.file("bare.h5");
  hdf5::File::create(bare).close();
  CHECK_THROWS_AS(read_run_file(bare), InputError);

  const std::string future = dir.file("future.h5");
  write_run_file(future, synthetic_result());
  {
    hdf5::File f = hdf5::File::open(future, hdf5::Access::ReadWrite);
    f.set_int64("schema", 99);
    f.close();
  }
  CHECK_THROWS_WITH(read_run_file(future), Catch::Contains("schema 99 not supported"));
  CHECK_THROWS_AS(read_run_file(future), InputError);

  const std::string damaged = dir.file("damaged.h5");
  write_run_file(damaged, synthetic_result());
  {
    hdf5::File f = hdf5::File::open(damaged, hdf5::Access::ReadWrite);
    f.set_string("N_L", "many"); // an attribute of the wrong type
    f.close();
  }
  CHECK_THROWS_AS(read_run_file(damaged), InputError);

  CHECK_THROWS_AS(read_run_file(dir.path.string()), InputError); // a directory
}

TEST_CASE("a failing write leaves no file behind", "[run_record]") {
  TempDir dir;

  SECTION("into a directory that does not exist") {
    const std::string path = dir.file("no/such/dir/run.h5");
    CHECK_THROWS(write_run_file(path, synthetic_result()));
    CHECK_FALSE(fs::exists(path));
    CHECK_FALSE(fs::exists(temporary_path(path)));
    CHECK_THROWS_AS(check_output_writable(path), InputError);
  }

  SECTION("below a path that is a file") {
    const std::string blocker = dir.file("blocker");
    std::ofstream(blocker) << "x";
    const std::string path = blocker + "/run.h5";
    CHECK_THROWS(write_run_file(path, synthetic_result()));
    CHECK_FALSE(fs::exists(path));
    CHECK_THROWS_AS(check_output_writable(path), InputError);
  }

  SECTION("into a directory without write permission") {
    // root writes through permission bits; /sys refuses new files even to root, so as root
    // the same refusal is asserted there instead of being skipped.
    if (::geteuid() == 0) {
      const std::string path = "/sys/bijam-test-run.h5";
      CHECK_THROWS(write_run_file(path, synthetic_result()));
      CHECK_THROWS_AS(check_output_writable(path), InputError);
      CHECK_FALSE(fs::exists(path));
    } else {
      const fs::path locked = dir.path / "locked";
      fs::create_directories(locked);
      fs::permissions(locked, fs::perms::owner_read | fs::perms::owner_exec);
      const std::string path = (locked / "run.h5").string();
      CHECK_THROWS(write_run_file(path, synthetic_result()));
      CHECK_THROWS_AS(check_output_writable(path), InputError);
      fs::permissions(locked, fs::perms::owner_all);
      CHECK(fs::is_empty(locked));
    }
  }

  SECTION("a write that fails halfway removes its temporary and keeps an older file") {
    const std::string path = dir.file("run.h5");
    std::ofstream(path) << "older contents";
    RunResult bad = synthetic_result();
    bad.traces.push_back(Trace{"a/b", {}}); // not a storable branch name
    CHECK_THROWS(write_run_file(path, bad));
    CHECK_FALSE(fs::exists(temporary_path(path)));
    std::ifstream in(path);
    std::string contents;
    std::getline(in, contents);
    CHECK(contents == "older contents");
    std::size_t entries = 0;
    for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir.path))
      ++entries;
    CHECK(entries == 1);
  }

  SECTION("a directory or a device as the output is refused before any run") {
    CHECK_THROWS_AS(check_output_writable(dir.path.string()), InputError);
    CHECK_THROWS_AS(check_output_writable("/dev/null"), InputError);
    CHECK_NOTHROW(check_output_writable(dir.file("fine.h5")));
    CHECK(fs::is_empty(dir.path));
  }
}

TEST_CASE("the HDF5 layer reads back what it writes, in order, empty included", "[hdf5]") {
  TempDir dir;
  const std::string path = dir.file("layer.h5");
  {
    hdf5::File f = hdf5::File::create(path);
    hdf5::Group g = f.create_group("g");
    g.set_string("s", "text");
    g.set_double("d", -0.0);
    g.set_int64("i", std::numeric_limits<std::int64_t>::min());
    g.set_uint64("u", std::numeric_limits<std::uint64_t>::max());
    g.set_bool("b", true);
    g.set_double("d", 2.5); // overwriting an attribute replaces it
    g.write_doubles("empty", {});
    g.write_strings("no_strings", {});
    g.write_strings("strings", {"", "a", "\xce\xb1"});
    g.write_uint8s("bytes", {0, 255});
    g.write_int64s("ints", {-1, 1});
    g.write_matrix("m", {1, 2, 3, 4, 5, 6}, 3, 2);
    CHECK_THROWS_AS(g.write_matrix("bad", {1, 2, 3}, 2, 2), hdf5::Error);
    f.create_group("z_first");
    f.create_group("a_second");
    f.close();
  }
  const hdf5::File f = hdf5::File::open(path);
  CHECK(f.links() == std::vector<std::string>{"g", "z_first", "a_second"});
  const hdf5::Group g = f.open_group("g");
  CHECK(g.attribute_names() == std::vector<std::string>{"s", "i", "u", "b", "d"});
  CHECK(g.get_string("s") == "text");
  CHECK(g.get_double("d") == 2.5);
  CHECK(g.get_int64("i") == std::numeric_limits<std::int64_t>::min());
  CHECK(g.get_uint64("u") == std::numeric_limits<std::uint64_t>::max());
  CHECK(g.get_bool("b"));
  CHECK(g.attribute_kind("b") == hdf5::AttributeKind::Bool);
  CHECK(g.attribute_kind("u") == hdf5::AttributeKind::UInt64);
  CHECK(g.read_doubles("empty").empty());
  CHECK(g.read_strings("no_strings").empty());
  CHECK(g.read_strings("strings") == std::vector<std::string>{"", "a", "\xce\xb1"});
  CHECK(g.read_uint8s("bytes") == std::vector<std::uint8_t>{0, 255});
  CHECK(g.read_int64s("ints") == std::vector<std::int64_t>{-1, 1});
  const hdf5::Matrix m = g.read_matrix("m");
  CHECK(m.rows == 3);
  CHECK(m.cols == 2);
  CHECK(m.data == std::vector<double>{1, 2, 3, 4, 5, 6});

  CHECK_THROWS_AS(g.get_double("s"), hdf5::Error);
  CHECK_THROWS_AS(g.get_string("missing"), hdf5::Error);
  CHECK_THROWS_AS(g.read_doubles("strings"), hdf5::Error);
  CHECK_THROWS_AS(g.read_doubles("m"), hdf5::Error); // rank 2, not 1
  CHECK_THROWS_AS(f.open_group("nope"), hdf5::Error);
  CHECK_THROWS_WITH(hdf5::File::open(dir.file("absent.h5")),
                    Catch::Contains("cannot open HDF5 file"));
}
