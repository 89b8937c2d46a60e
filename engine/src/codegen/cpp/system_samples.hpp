#pragma once
// The code of a System header for the outputs it defuzzifies over samples
// (system_samples.cpp): each output's set folded at every sample from its terms' tables, and
// the defuzzifier's scan of it, for one evaluation and for the batch.

#include <string>
#include <vector>

#include "fuzzy/engine/system_program.hpp"
#include "common/system_writing.hpp"

namespace fuzzy::system_code {

/// What the code for the sampled outputs needs of the support code, found while writing it.
struct SampledNeeds {
  bool paired = false;        ///< two outputs share one evaluation's lanes: vector_ops::pair()
  bool thresholds = false;    ///< a scan reads each sample's gt threshold: vector_ops::gt_from()
  bool lane_numbers = false;  ///< a scan counts samples a vector at a time: lane_numbers[]
};

/// For each defuzzify slot, a later one it shares one evaluation's two lanes with (or
/// no_partner): both outputs scanned the same way over as many samples, and the later one's
/// activations ready at the first. Laundry's two 500-sample means of maximum, one chain.
[[nodiscard]] std::vector<SystemProgram::Slot> integral_partners(const SystemProgram& p);

/// The block that computes defuzzify slot `slot` into it: its output's set over the samples
/// and the defuzzifier's result.
void write_integral(std::string& body, const SystemProgram& p, const Spelling& spelling, SampledNeeds& needs, SystemProgram::Slot slot);

/// The block that computes two partner slots (integral_partners) into them: one evaluation
/// scans both outputs at once, one in each lane; the batch one after the other.
void write_paired_integral(std::string& body, const SystemProgram& p, const Spelling& spelling, SampledNeeds& needs, SystemProgram::Slot first,
                           SystemProgram::Slot second);

}  // namespace fuzzy::system_code
