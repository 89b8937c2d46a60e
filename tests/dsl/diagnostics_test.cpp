#include "fuzzy/dsl/diagnostics.hpp"

#include <catch2/catch.hpp>

using fuzzy::dsl::Diagnostic;
using fuzzy::dsl::Severity;
using fuzzy::dsl::Source;

TEST_CASE("a diagnostic prints as GCC does: location, message, line and caret", "[diagnostics]") {
  const Source source{"x.fuzzy", "system s\ninput a {\n  N = tri(1, 2)\n}\n"};
  const Diagnostic d{Severity::error, {3, 7, 23}, "unknown shape 'tri'"};
  CHECK(format(source, d) ==
        "x.fuzzy:3:7: error: unknown shape 'tri'\n"
        "    3 |   N = tri(1, 2)\n"
        "      |       ^\n");
}

TEST_CASE("tabs are kept so the caret lines up and CR or control bytes are not printed", "[diagnostics]") {
  const Source source{"t.fuzzy", "a\r\n\tb\x01 c\r\n"};
  const Diagnostic d{Severity::warning, {2, 5, 7}, "here"};
  CHECK(format(source, d) ==
        "t.fuzzy:2:5: warning: here\n"
        "    2 | \tb? c\n"
        "      | \t   ^\n");
}

TEST_CASE("a note with no place prints the file only", "[diagnostics]") {
  const Source source{"n.fuzzy", ""};
  CHECK(format(source, Diagnostic{Severity::note, {}, "and 3 more"}) == "n.fuzzy: note: and 3 more\n");
}

TEST_CASE("colour only when asked", "[diagnostics]") {
  const Source source{"c.fuzzy", "x\n"};
  const Diagnostic d{Severity::error, {1, 1, 0}, "m"};
  CHECK(format(source, d, true).find("\033[01;31m") != std::string::npos);
  CHECK(format(source, d, false).find('\033') == std::string::npos);
}
