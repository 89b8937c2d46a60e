// libFuzzer target: any bytes as an FLL file. Reading must never crash, hang
// or leak; a system that reads goes through fuzz::exercise (evaluation and
// import), and its FLL export must read back to the same system.
//
//   see tests/fuzz/README.md for the build and run commands

#include <cstdint>
#include <cstdlib>
#include <string>

#include "exercise.hpp"
#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/engine/export.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzzy::dsl::Source source{"fuzz.fll", std::string(reinterpret_cast<const char*>(data), size)};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto system = fuzzy::dsl::read_fll(source, diagnostics);
  (void)fuzzy::dsl::format(source, diagnostics);
  if (!system || !fuzz::exercise(*system)) return 0;
  fuzzy::dsl::Diagnostics again;
  const auto back = fuzzy::dsl::read_fll({"fuzz.fll", fuzzy::export_fll(*system)}, again);
  if (!back || !fuzzy::same_meaning(*back, *system)) std::abort();
  return 0;
}
