#pragma once
// A System (read from FLL) as a .fuzzy file under `semantics fuzzylite`.

#include <stdexcept>
#include <string>

#include "fuzzy/engine/system.hpp"

namespace fuzzy::dsl {

/// Something the system has that a .fuzzy file cannot say; `origin` is where
/// it came from ("Laundry.fll:12"), or empty.
struct ImportError : std::runtime_error {
  ImportError(std::string where, const std::string& message) : std::runtime_error(message), origin(std::move(where)) {}
  std::string origin;
};

/// The .fuzzy text that means `system`: in fmt's layout, each part under a
/// comment saying where it came from. Reading it back gives a system of the
/// same meaning (checked before returning). Throws ImportError.
[[nodiscard]] std::string to_fuzzy(const System& system);

}  // namespace fuzzy::dsl
