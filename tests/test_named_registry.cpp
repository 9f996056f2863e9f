#include "packing/named_registry.hpp"

#include <catch2/catch.hpp>
#include <fmt/format.h>

#include <string>
#include <thread>
#include <vector>

using namespace bijam;

namespace {
using Registry = NamedRegistry<int>;
std::vector<Registry::Named> two_builtins() {
  return {{"first", 1}, {"second", 2}};
}
} // namespace

TEST_CASE("a named registry starts with its built-in entries, in their order") {
  const Registry r("widget", two_builtins);
  CHECK(r.names() == std::vector<std::string>{"first", "second"});
  CHECK(r.find("second") == 2);
  CHECK(r.names_text() == "first or second");
  CHECK(r.what() == "widget");
}

TEST_CASE("an added entry is found by name and a taken or empty name is refused") {
  Registry r("widget", two_builtins);
  const int& first = r.find("first");
  CHECK(r.add("third", 3));
  CHECK_FALSE(r.add("first", 10));
  CHECK_FALSE(r.add("", 4));
  CHECK(r.find("first") == 1);
  CHECK(&r.find("first") == &first); // addresses stay valid as entries are added
  CHECK(r.find("third") == 3);
  CHECK(r.names_text() == "first, second or third");
  CHECK(r.contains("third"));
  CHECK(r.find_if_present("fourth") == nullptr);
}

TEST_CASE("an unknown name gets one line naming what is allowed") {
  const Registry r("widget", two_builtins);
  try {
    (void)r.find("gadget");
    FAIL("an unknown name was found");
  } catch (const InputError& e) {
    CHECK(std::string(e.what()) == "unknown widget 'gadget': allowed are first or second");
  }
}

TEST_CASE("entries added from several threads are all kept") {
  Registry r("widget", two_builtins);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&r, t] {
      for (int k = 0; k < 50; ++k)
        r.add(fmt::format("w{}-{}", t, k), k);
    });
  for (auto& th : threads)
    th.join();
  CHECK(r.names().size() == 2 + 4 * 50);
  CHECK(r.find("w3-49") == 49);
}

TEST_CASE("names are written as one list rule everywhere") {
  CHECK(names_text({}) == "");
  CHECK(names_text({"a"}) == "a");
  CHECK(names_text({"a", "b"}) == "a or b");
  CHECK(names_text({"a", "b", "c"}) == "a, b or c");
}
