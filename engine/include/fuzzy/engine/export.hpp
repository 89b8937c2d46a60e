#pragma once
// Exporters to other fuzzy tools' formats, from a System.

#include <stdexcept>
#include <string>
#include <vector>

#include "fuzzy/engine/system.hpp"

namespace fuzzy {

/// A System in FLL, every number the shortest text that reads back to the same
/// double: fuzzylite reading it computes what `system` means. A fuzzylite
/// system is written key for key; one in fuzzc's semantics as the fuzzylite
/// system that computes its values (fuzzylite's Takagi–Sugeno average runs
/// over rules, fuzzc's over output terms after aggregating their rules: with
/// max aggregation each output term becomes one rule whose antecedent joins its
/// rules with `or`, with sum one rule per rule), except that fuzzylite treats
/// activations below its tolerance (1e-6 by default) as 0; a MATLAB system
/// throws ExportError.
[[nodiscard]] std::string export_fll(const System& system);

/// A model the target format cannot express with fuzzc's meaning.
struct ExportError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

/// A System as a MATLAB FIS. One in MATLAB's semantics (from a FIS or
/// `semantics matlab`) is written so that it reads back to the same system; a
/// fuzzylite system means what a FIS cannot say and throws ExportError.
///
/// One in fuzzc's semantics becomes a Sugeno FIS with constant outputs, one FIS
/// rule per rule, as Octave's fuzzy-logic-toolkit and MATLAB read it. A Sugeno FIS
/// combines, with its AggMethod, the rules whose outputs stand at one value,
/// then averages over values: fuzzc's meaning when an output's values are
/// distinct, or with aggregation sum; otherwise throws ExportError. Shoulders
/// become trapezoids reaching past the Range, which holds every breakpoint (see
/// `extent`), and FIS tools take inputs only inside it (MATLAB clips, Octave
/// refuses); beyond it fuzzc's memberships are constant, so clipping loses
/// nothing. FIS has no default value: where no rule fires, Octave's toolkit
/// stops with an error, and other tools pick a value of their own.
[[nodiscard]] std::string export_fis(const System& system);

/// What the FIS export_fis() writes means differently in MATLAB than `system`
/// does, one sentence each (the file repeats them as comments): a System in
/// fuzzc's semantics with several outputs, whose average MATLAB divides by
/// every rule's firing strength. Empty when there is nothing to say.
[[nodiscard]] std::vector<std::string> fis_export_warnings(const System& system);

}  // namespace fuzzy
