#include "fuzzy/engine/csv.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <random>

namespace csv = fuzzy::csv;

TEST_CASE("a table: header, rows, any column order, extra columns ignored", "[csv]") {
  const auto table = csv::parse("t,b,a\r\n0, 2 ,1\n\n0.5,-3e2,+4\n");
  CHECK(table.header == std::vector<std::string>{"t", "b", "a"});
  REQUIRE(table.rows.size() == 2);
  CHECK(table.lines == std::vector<std::size_t>{2, 4});
  const std::vector<std::string> names{"a", "b"};
  CHECK(csv::numbers(table, names) == std::vector<std::vector<double>>{{1, 2}, {4, -300}});
}

TEST_CASE("quoted fields keep commas, quotes and newlines", "[csv]") {
  const auto table = csv::parse("\xEF\xBB\xBFname,x\n\"a, \"\"b\"\"\nc\",1\nd,2\n");
  REQUIRE(table.rows.size() == 2);
  CHECK(table.rows[0][0] == "a, \"b\"\nc");
  CHECK(table.lines == std::vector<std::size_t>{2, 4});
}

TEST_CASE("malformed tables name the offending line", "[csv]") {
  const std::vector<std::string> names{"x"};
  const auto [text, line, message] = GENERATE(table<std::string, std::size_t, std::string>({
      {"x,y\n1,2\n3\n", 3, "row has 1 fields but the header has 2"},
      {"x,y\n1,2\n3,4,5\n", 3, "row has 3 fields but the header has 2"},
      {"y\n1\n", 1, "no column 'x' in the header"},
      {"x\n1\nabc\n", 3, "column 'x': 'abc' is not a number"},
      {"x\n1\n1.5.2\n", 3, "column 'x': '1.5.2' is not a number"},
      {"x,y\n1,2\n,3\n", 3, "column 'x': '' is not a number"},
      {"x\n\"1\n", 2, "a quoted field is not closed"},
      {"", 0, "the file is empty; expected a header line naming the columns"},
  }));
  INFO(text);
  try {
    (void)csv::numbers(csv::parse(text), names);
    FAIL("no error");
  } catch (const csv::Error& e) {
    CHECK(e.line() == line);
    CHECK(std::string(e.what()) == message);
  }
}

TEST_CASE("numbers print as the shortest text that reads back exactly", "[csv]") {
  CHECK(csv::format_number(0.1) == "0.1");
  CHECK(csv::format_number(-24) == "-24");
  CHECK(csv::format_number(std::numeric_limits<double>::quiet_NaN()) == "nan");
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1e3, 1e3);
  for (int i = 0; i < 1000; ++i) {
    const double x = u(rng);
    CHECK(std::strtod(csv::format_number(x).c_str(), nullptr) == x);
  }
}
