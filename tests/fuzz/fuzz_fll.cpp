// libFuzzer target: any bytes as an FLL file. Reading must never crash, hang
// or leak; a system that reads must evaluate on its own parameters and the
// special values without fault (in order, on one state); `fuzzc import` must
// either refuse with ImportError or write a .fuzzy file that means the same
// system (it checks that itself: a logic_error is a finding); and the FLL
// export must read back to the same system.
//
//   see tests/fuzz/README.md for the build and run commands

#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <string>

#include "fuzzy/dsl/fll.hpp"
#include "fuzzy/dsl/import.hpp"
#include "fuzzy/engine/export.hpp"
#include "fuzzy/engine/inference.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const fuzzy::dsl::Source source{"fuzz.fll", std::string(reinterpret_cast<const char*>(data), size)};
  fuzzy::dsl::Diagnostics diagnostics;
  const auto system = fuzzy::dsl::read_fll(source, diagnostics);
  (void)fuzzy::dsl::format(source, diagnostics);
  if (!system || system->inputs.size() > 16) return 0;
  std::size_t work = 0;
  for (const auto& o : system->outputs) work += static_cast<std::size_t>(o.defuzzifier.resolution) * (o.terms.size() + 1);
  if (work > 1'000'000) return 0;  // a huge resolution is valid, only slow

  const double specials[] = {0.0, -0.0, 1e300, -1e300, INFINITY, -INFINITY, NAN};
  fuzzy::SystemState state = fuzzy::initial_state(*system);
  std::vector<double> x(system->inputs.size());
  for (std::size_t round = 0; round < 10; ++round) {
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto& terms = system->inputs[i].terms;
      const auto* p = terms.empty() ? nullptr : &terms[(round + i) % terms.size()].parameters;
      x[i] = round < 4 && p != nullptr && !p->empty() ? (*p)[round % p->size()] : specials[(round + i) % 7];
    }
    (void)fuzzy::evaluate(*system, x, state);
  }
  try {
    (void)fuzzy::dsl::to_fuzzy(*system);
  } catch (const fuzzy::dsl::ImportError&) {
  }
  fuzzy::dsl::Diagnostics again;
  const auto back = fuzzy::dsl::read_fll({"fuzz.fll", fuzzy::export_fll(*system)}, again);
  if (!back || !fuzzy::same_meaning(*back, *system)) std::abort();
  return 0;
}
