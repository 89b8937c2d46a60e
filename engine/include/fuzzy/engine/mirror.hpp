#pragma once
// Mirrored outputs: two outputs of a FuzzcForm that compute one function of
// different memberships — the thesis's right and left wheels, whose rule maps
// are each other's with vel_right for vel_left and the curvature's N and P
// swapped. A header can then run one output's steps on pairs of memberships and
// get both outputs from each instruction (two lanes of one vector).

#include <cstddef>
#include <optional>
#include <vector>

#include "fuzzy/engine/fuzzc_form.hpp"

namespace fuzzy {

struct MirroredOutputs {
  std::size_t first = 0;   ///< the output whose steps run on pairs
  std::size_t second = 0;  ///< the output that takes lane 1
  /// Per slot: the slot that stands in for it in `second`'s computation. The
  /// constants stand for themselves; so does every slot `first` does not read.
  std::vector<FuzzcForm::Slot> partner;
};

/// The first pair of outputs (in output order) for which a renaming of the
/// memberships σ — each input read by `first` to one input read by `second`
/// with as many terms, its terms in the same or the reverse order — makes
/// `second` compute `first`'s function bit for bit:
///   - for every term k, activation_second(k) = σ(activation_first(k)) as
///     lattice polynomials: with min and max (a distributive lattice, and both
///     exact) two expressions are the same function, to the bit, exactly when
///     their reduced disjunctive normal forms are equal — whatever each one's
///     factoring;
///   - the outputs' term values and defaults are equal, so their sums and
///     defuzzification are the same operations.
/// nullopt when the operators are not min and max (rounding then depends on each
/// output's own order), when no renaming fits, or when a normal form would grow
/// past a few thousand clauses.
[[nodiscard]] std::optional<MirroredOutputs> find_mirrored_outputs(const FuzzcForm& program);

}  // namespace fuzzy
