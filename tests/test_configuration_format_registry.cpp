// A configuration format is an entry of one table (io/configuration_formats.hpp): a test-only
// format added with one add() call is written and read by name, by extension and by content
// through the io/ functions `bijam export` and `bijam analyse` use, and through those commands
// themselves, run in-process; the packing comes back exactly.
#include "cli_support.hpp"
#include "in_process_support.hpp"
#include "io/configuration_formats.hpp"
#include "io/configuration_io.hpp"
#include "io/configuration_text.hpp"
#include "io/run_record.hpp"
#include "packing/composition.hpp"
#include "packing/initial_configuration.hpp"

#include <catch2/catch.hpp>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <unistd.h>

using namespace bijam;
using namespace bijam::configuration_text;
namespace fs = std::filesystem;
using bijam::test::TempDir;

namespace {

// "columns": a first line naming the format, the box side, then x y r (and the labels) per disk.
constexpr const char* columns_signature = "# columns";

ReadConfiguration read_columns(std::istream& is, const std::string& name) {
  Lines in(is, name);
  if (!in.next_nonblank(false) || trim(in.line()) != columns_signature)
    in.fail("not a columns file");
  RawConfiguration raw;
  if (!in.next_nonblank(false))
    in.fail_at_end("no box line");
  const auto box = split(in.line());
  if (box.size() != 2 || box[0] != "box")
    in.fail("expected 'box L'");
  raw.lx = raw.ly = in.number_field(box[1], "the box side");
  raw.box_line = in.number();
  while (in.next_nonblank(false)) {
    const auto t = split(in.line());
    if (t.size() < 3)
      in.fail("expected x y r");
    raw.disks.push_back({in.number_field(t[0], "x"), in.number_field(t[1], "y"),
                         in.radius_field(t[2], "r"), 0, in.number()});
  }
  return finish(std::move(raw), name);
}

void write_columns(std::ostream& out, const Packing& p, const DiskLabels& labels) {
  out << columns_signature << "\nbox " << exact(p.box) << "\n";
  for (std::size_t i = 0; i < p.size(); ++i)
    out << coordinate(p, i, 0) << " " << coordinate(p, i, 1) << " " << exact(p.radius[i])
        << label_columns(labels, i) << "\n";
}

ConfigurationFormatEntry columns_format() {
  ConfigurationFormatEntry e;
  e.extensions = {".cols"};
  e.recognises = [](std::string_view first_line) { return trim(first_line) == columns_signature; };
  e.read = read_columns;
  e.write = write_columns;
  e.is_bijam_export = [](const std::string& head) {
    return head.rfind(std::string(columns_signature) + "\n", 0) == 0;
  };
  return e;
}

// Once per test process; the table keeps the first registration of a name.
void register_columns() {
  static const bool added = configuration_formats().add("columns", columns_format());
  REQUIRE(configuration_formats().contains("columns"));
  (void)added;
}

// The positions wrapped into the box and the radii, as every format writes them, exactly.
void require_same_disks(const Packing& original, const Packing& back) {
  REQUIRE(back.size() == original.size());
  REQUIRE(back.box == original.box);
  for (std::size_t i = 0; i < original.size(); ++i) {
    INFO("disk " << i);
    REQUIRE(back.radius[i] == original.radius[i]);
    REQUIRE(back.species[i] == original.species[i]);
    REQUIRE(back.pos[2 * i] == wrapped(original.pos[2 * i], original.box));
    REQUIRE(back.pos[2 * i + 1] == wrapped(original.pos[2 * i + 1], original.box));
  }
}

} // namespace

TEST_CASE("a registered format is found by name, by extension and by content", "[formats]") {
  register_columns();
  CHECK(configuration_formats().names_text() == "lammps-dump, lammps-data, xyz or columns");
  CHECK(configuration_format_from_name("columns") == "columns");
  CHECK(configuration_format_from_extension("dir/a.COLS") == std::optional<std::string>("columns"));
  CHECK(configuration_format_from_extension("a.xyz") == std::optional<std::string>("xyz"));
  CHECK_FALSE(configuration_format_from_extension("a.txt"));
  CHECK(configuration_extensions_text() == ".dump .lammpstrj, .data .lmp, .xyz .extxyz, .cols");
  CHECK_THROWS_WITH(configuration_format_from_name("rows"),
                    "unknown configuration format 'rows': allowed are lammps-dump, lammps-data, "
                    "xyz or columns");

  const Packing p = random_packing(composition_from_xs(0.6, 0.3, 40), 0.82, 5);
  DiskLabels labels;
  for (std::size_t i = 0; i < p.size(); ++i) {
    labels.z.push_back(static_cast<int>(i % 6));
    labels.cls.push_back(static_cast<int>(i % 3));
  }
  TempDir dir("format_registry");
  // By name into a file of no known extension, read back by its content.
  const std::string untyped = dir.file("packing.txt");
  write_configuration_file(untyped, p, "columns", labels);
  std::ifstream head_in(untyped);
  std::string head((std::istreambuf_iterator<char>(head_in)), std::istreambuf_iterator<char>());
  CHECK(head.rfind("# columns\nbox ", 0) == 0);
  CHECK(is_bijam_configuration(head));
  const ReadConfiguration by_content = read_configuration_file(untyped);
  CHECK(by_content.length_scale == 1.0);
  CHECK(by_content.delta == 0.6);
  require_same_disks(p, by_content.packing);

  // By extension, and through a stream by name.
  const std::string typed = dir.file("packing.cols");
  write_configuration_file(typed, p, "columns");
  require_same_disks(p, read_configuration_file(typed).packing);
  std::istringstream text(head);
  require_same_disks(p, read_configuration(text, "columns", "text").packing);

  // The built-in formats still read as before beside it.
  const std::string xyz = dir.file("packing.xyz");
  write_configuration_file(xyz, p, ConfigurationFormat::ExtendedXyz, labels);
  require_same_disks(p, read_configuration_file(xyz).packing);
}

TEST_CASE("bijam export and analyse, run in-process, write and read a registered format",
          "[formats]") {
  register_columns();
  TempDir dir("format_registry");
  const std::string run = dir.file("run.h5");
  const bijam::test::InProcess made = bijam::test::run_in_process(
      {"run", "--delta", "0.5", "--xs", "0.3", "-N", "16", "--seed", "3", "-o", run, "--quiet"});
  INFO(made.err);
  REQUIRE(made.status == 0);
  const Packing j1 = read_run_file(run).state_j1->packing;

  const std::string by_extension = dir.file("j1.cols");
  const bijam::test::InProcess exported =
      bijam::test::run_in_process({"export", run, "--state", "J1", "-o", by_extension});
  INFO(exported.err);
  REQUIRE(exported.status == 0);
  CHECK_THAT(exported.out, Catch::EndsWith(" to " + by_extension + " as columns\n"));
  require_same_disks(j1, read_configuration_file(by_extension).packing);

  const std::string by_name = dir.file("j1.out");
  REQUIRE(bijam::test::run_in_process(
              {"export", run, "--state", "J1", "--format", "columns", "-o", by_name, "--quiet"})
              .status == 0);
  require_same_disks(j1, read_configuration_file(by_name).packing);
  // An export of this format is bijam's own, so a second export may replace it.
  CHECK(bijam::test::run_in_process(
            {"export", run, "--state", "J1", "--format", "columns", "-o", by_name, "--quiet"})
            .status == 0);

  const bijam::test::InProcess analysed =
      bijam::test::run_in_process({"analyse", by_extension, "--json"});
  INFO(analysed.err);
  REQUIRE(analysed.status == 0);
  const auto j = nlohmann::json::parse(analysed.out);
  CHECK(j["input_format"] == "columns");
  CHECK(j["states"]["input"]["N"] == 16);
  CHECK(j["states"]["input"]["phi"].get<double>() == j1.phi());

  const bijam::test::InProcess help = bijam::test::run_in_process({"export", "--help"});
  CHECK_THAT(help.out, Catch::Contains("lammps-dump, lammps-data, xyz or columns"));
  CHECK_THAT(help.out, Catch::Contains(".xyz .extxyz, .cols)"));
}
