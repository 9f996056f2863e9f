#include "packing/error.hpp"
#include "sweeps/grid.hpp"
#include "sweeps/shard.hpp"

#include <catch2/catch.hpp>
#include <set>

using namespace bijam;

TEST_CASE("grid files give lists, ranges, seeds and options", "[sweeps]") {
  const Grid g = parse_grid(R"(
backend = "fire"
N = 200
delta = [0.15, 0.5]
xs = { from = 0.05, to = 0.2, step = 0.05 }
realisations = 3
[options]
contact = "harmonic"
phi-max = 0.9
)",
                            "test.toml");
  CHECK(g.n == 200);
  CHECK(g.deltas == std::vector<double>{0.15, 0.5});
  CHECK(g.compositions == std::vector<double>{0.05, 0.1, 0.15, 0.2});
  CHECK(g.seeds == std::vector<std::uint64_t>{1, 2, 3});
  REQUIRE(g.options.size() == 2);
  CHECK(g.options[0] == std::make_pair(std::string("contact"), std::string("harmonic")));
  const auto tasks = grid_tasks(g);
  REQUIRE(tasks.size() == 2 * 4 * 3);
  // Stable order: delta outermost, then composition, then seed.
  CHECK(tasks[0].delta == 0.15);
  CHECK(tasks[0].seed == 1);
  CHECK(tasks[2].seed == 3);
  CHECK(tasks[3].composition == 0.1);
  CHECK(tasks[12].delta == 0.5);
  for (std::size_t k = 0; k < tasks.size(); ++k)
    CHECK(tasks[k].index == k);
  const auto args = tasks[5].run_arguments(g);
  CHECK(std::find(args.begin(), args.end(), "--phi-max") != args.end());
  CHECK(std::find(args.begin(), args.end(), "--xs") != args.end());
}

TEST_CASE("the paper's preset is the paper's grid", "[sweeps]") {
  const Grid g = load_grid(std::string(BIJAM_SOURCE_DIR) + "/sweeps/paper.toml");
  CHECK(g.deltas.size() == 16);
  CHECK(g.compositions.size() == 20);
  CHECK(g.compositions.front() == 0.05);
  CHECK(g.compositions.back() == 1.0);
  CHECK(g.seeds.size() == 3);
  CHECK(g.n == 5000);
  CHECK(grid_tasks(g).size() == 960);
  CHECK(g.hash.size() == 16);
  const Grid q = load_grid(std::string(BIJAM_SOURCE_DIR) + "/sweeps/quick.toml");
  CHECK(grid_tasks(q).size() > 4);
}

// Issue 26's 3D corner: delta 0.1-0.4 x X_S 0.05-0.4, N >= 5000 spheres, both backends on the
// same tasks (so each seed's DEM run starts from its FIRE run's spheres), at least 2 seeds.
TEST_CASE("the 3D corner presets are spheres on the issue's corner, the same tasks for both "
          "backends",
          "[sweeps]") {
  const Grid fire = load_grid(std::string(BIJAM_SOURCE_DIR) + "/sweeps/sphere-fire-corner.toml");
  const Grid dem = load_grid(std::string(BIJAM_SOURCE_DIR) + "/sweeps/sphere-dem-corner.toml");
  CHECK(fire.backend == "fire");
  CHECK(dem.backend == "dem");
  for (const Grid* g : {&fire, &dem}) {
    CHECK(g->n >= 5000);
    CHECK(g->seeds.size() >= 2);
    CHECK(g->composition_key == "xs");
    CHECK(g->deltas.front() == 0.1);
    CHECK(g->deltas.back() == 0.4);
    CHECK(g->compositions.front() == Approx(0.05));
    CHECK(g->compositions.back() == Approx(0.4));
    const auto dimension = std::find(g->options.begin(), g->options.end(),
                                     std::pair<std::string, std::string>{"dimension", "3"});
    CHECK(dimension != g->options.end());
  }
  const auto fire_tasks = grid_tasks(fire);
  const auto dem_tasks = grid_tasks(dem);
  REQUIRE(fire_tasks.size() == dem_tasks.size());
  CHECK(fire_tasks.size() == 7 * 8 * 2);
  for (std::size_t k = 0; k < fire_tasks.size(); ++k) {
    CHECK(fire_tasks[k].delta == dem_tasks[k].delta);
    CHECK(fire_tasks[k].composition == dem_tasks[k].composition);
    CHECK(fire_tasks[k].seed == dem_tasks[k].seed);
  }
}

TEST_CASE("bad grid files are refused with a line naming the problem", "[sweeps]") {
  auto message = [](const std::string& text) {
    try {
      parse_grid(text, "bad.toml");
    } catch (const InputError& e) {
      return std::string(e.what());
    }
    return std::string("accepted");
  };
  CHECK_THAT(message("delta = [0.5\n"), Catch::Contains("does not parse"));
  CHECK_THAT(message("delta = [0.5]\nxs = [0.1]\ncolour = 3\n"), Catch::Contains("colour"));
  CHECK_THAT(message("delta = []\nxs = [0.1]\n"), Catch::Contains("empty"));
  CHECK_THAT(message("delta = [1.5]\nxs = [0.1]\n"), Catch::Contains("outside (0, 1]"));
  CHECK_THAT(message("delta = [0.5]\nxs = [1.1]\n"), Catch::Contains("outside [0, 1]"));
  CHECK_THAT(message("delta = [0.5]\n"), Catch::Contains("xs or fn"));
  CHECK_THAT(message("xs = [0.5]\n"), Catch::Contains("delta is missing"));
  CHECK_THAT(message("delta = [0.5]\nxs = [0.1]\nfn = [0.1]\n"), Catch::Contains("one of xs"));
  CHECK_THAT(message("delta = {from = 0.1, to = 0.5}\nxs = [0.1]\n"), Catch::Contains("step"));
  CHECK_THAT(message("delta = {from = 0.5, to = 0.1, step = 0.1}\nxs = [0.1]\n"),
             Catch::Contains("to >= from"));
  CHECK_THAT(message("delta = [0.5]\nxs = [0.1]\nbackend = \"lammps\"\n"),
             Catch::Contains("backend"));
  CHECK_THAT(message("delta = [0.5]\nxs = [0.1]\nN = 1\n"), Catch::Contains("N must"));
  CHECK_THAT(message("delta = [0.5]\nxs = [0.1]\nrealisations = 0\n"),
             Catch::Contains("realisations"));
  CHECK_THAT(message("delta = [0.5]\nxs = [\"a\"]\n"), Catch::Contains("number"));
  // A mistyped key, in the grid or in a range, gets the one unknown-name line.
  CHECK(message("delta = [0.5]\nxs = [0.1]\ncolour = 3\n") ==
        "grid: unknown key 'colour': allowed are backend, N, delta, xs or fn, realisations or "
        "seeds, options, name or description");
  CHECK(message("delta = {from = 0.1, to = 0.5, stpe = 0.1}\nxs = [0.1]\n") ==
        "grid: unknown key in range delta 'stpe': allowed are from, to or step");
  CHECK(message("delta = [0.5]\nxs = [0.1]\nseeds = {from = 1, upto = 3}\n") ==
        "grid: unknown key in range seeds 'upto': allowed are from, to or step");
}

TEST_CASE("shards cover every task exactly once", "[sweeps]") {
  for (std::size_t n : {1, 2, 3, 7, 64, 100}) {
    std::vector<int> owner(250, 0);
    for (std::size_t k = 1; k <= n; ++k) {
      const Shard s = parse_shard(std::to_string(k) + "/" + std::to_string(n));
      for (std::size_t t = 0; t < owner.size(); ++t)
        owner[t] += s.holds(t);
    }
    for (int o : owner)
      CHECK(o == 1);
  }
}

TEST_CASE("bad shard specs are refused", "[sweeps]") {
  for (const char* bad : {"0/4", "5/4", "4", "/4", "a/b", "1/0", "1/4x", "-1/4", ""})
    CHECK_THROWS_AS(parse_shard(bad), InputError);
  CHECK(parse_shard("3/64").k == 3);
  CHECK(parse_shard("3/64").n == 64);
}

TEST_CASE("the grid hash is of what the grid asks for, not of its text", "[sweeps]") {
  const std::string text = "backend = \"fire\"\nN = 64\ndelta = [0.5, 0.9]\nxs = [0.1]\n"
                           "seeds = [1, 2]\n[options]\nphi-max = 0.95\n";
  const Grid g = parse_grid(text, "a.toml");
  // Comments, spacing and free text do not change which packings run.
  CHECK(parse_grid("# my grid\n" + text + "# the end\n", "b.toml").hash == g.hash);
  CHECK(parse_grid("name = \"x\"\n" + text, "b.toml").hash == g.hash);
  CHECK(parse_grid("N   =   64\nbackend = \"fire\"\ndelta = [0.5, 0.9]\nxs = [0.1]\nseeds = "
                   "[1, 2]\n[options]\nphi-max = 0.95\n",
                   "c.toml")
            .hash == g.hash);
  // Anything that changes a packing does.
  std::string other = text;
  other.replace(other.find("0.95"), 4, "0.94");
  CHECK(parse_grid(other, "d.toml").hash != g.hash);
  other = text;
  other.replace(other.find("[1, 2]"), 6, "[1, 3]");
  CHECK(parse_grid(other, "e.toml").hash != g.hash);
  // Values reach `bijam run` as the shortest text that reads back exactly.
  const std::vector<std::string> args = grid_tasks(g)[2].run_arguments(g);
  CHECK(std::find(args.begin(), args.end(), "0.9") != args.end());
  CHECK(std::find(args.begin(), args.end(), "0.95") != args.end());
}

TEST_CASE("grid values are what they look like: decimal numbers, bare numbers, text names",
          "[sweep][grid]") {
  const std::string head = "backend = \"fire\"\nN = 64\nxs = [0.3]\n";
  CHECK_THROWS_WITH(parse_grid(head + "delta = [0x1]\n", "g.toml"),
                    Catch::Contains("must be a decimal number"));
  CHECK_THROWS_WITH(parse_grid(head + "delta = [0b1]\n", "g.toml"),
                    Catch::Contains("must be a decimal number"));
  CHECK_THROWS_WITH(parse_grid(head + "delta = [0.5]\nname = 5\n", "g.toml"),
                    Catch::Contains("name must be a string"));
  CHECK_THROWS_WITH(parse_grid(head + "delta = [0.5]\n[options]\nphi-max = \"0.95\"\n", "g.toml"),
                    Catch::Contains("a number in quotes"));
  // The forms that mean what they say still parse.
  const Grid g = parse_grid(head + "delta = [1, 0.5]\nname = \"five\"\n[options]\nphi-max = "
                                   "0.95\ncontact = \"harmonic\"\n",
                            "g.toml");
  CHECK(g.deltas == std::vector<double>{1.0, 0.5});
}
