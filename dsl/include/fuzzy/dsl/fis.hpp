#pragma once
// Reads MATLAB's FIS (what readfis reads and writefis writes) into a System
// that means what MATLAB's evalfis computes: exact comparisons, Mamdani
// outputs sampled at 101 points from one end of the range to the other, the
// middle of the range when no rule fires, Sugeno averages over every rule.
// Octave's fuzzy-logic-toolkit extensions are read with Octave's meaning
// (MATLAB has none for them): its norms by name and its fractional rule codes
// (2.3: term 2 with the hedge μ^3). Whatever evalfis would reject, or would
// hand to user code (a method or membership function MATLAB does not have),
// is a located error.

#include <optional>

#include "fuzzy/dsl/diagnostics.hpp"
#include "fuzzy/engine/system.hpp"

namespace fuzzy::dsl {

/// The samples MATLAB's evalfis takes of a Mamdani output (NumSamplePoints).
inline constexpr int fis_sample_points = 101;

/// Records every error in `diagnostics`; returns the system only when there was none.
[[nodiscard]] std::optional<System> read_fis(const Source& source, Diagnostics& diagnostics);

}  // namespace fuzzy::dsl
