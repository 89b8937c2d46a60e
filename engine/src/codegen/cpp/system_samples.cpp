// The code of a System header for the outputs it defuzzifies over samples: the set folded
// at each sample from the output terms' tables (constants of the system), and the
// defuzzifier's scan of it. One evaluation folds vectors of samples beside the scan's
// chain; the batch, whose lanes are states, folds sample by sample over runs of samples.
// Reads the IR only.

#include "cpp/system_samples.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <utility>

#include "fuzzy/engine/codegen.hpp"
#include "common/system_code.hpp"

namespace fuzzy::system_code {
namespace {

using Op = SystemProgram::Op;
using Slot = SystemProgram::Slot;

/// How an output's set is folded at a sample. fuzzylite folds the activated terms only:
/// y = S(y, T(table, degree)) for each that fired. Where the tables are finite and
/// not below +0, T is Minimum or AlgebraicProduct and S Maximum or AlgebraicSum, an
/// activation that did not fire may enter with degree +0 instead, which leaves y as
/// it is (T(t, +0) = +0 and S(y, +0) = y for every y the fold reaches), so no select
/// is needed; with Minimum and Maximum on numbers, fuzzylite's NaN-skipping min and max
/// are the plain instructions.
struct FoldPlan {
  bool zero_degree = false;  ///< non-fired activations enter with degree +0
  /// S is Maximum and each implied value a number >= +0 that is never -0, or NaN (an
  /// AlgebraicProduct by an infinite degree): fuzzylite's max skips the NaN, and
  /// O::max(implied, y), implied > y ? implied : y, returns y for it; y stays a number >= +0.
  bool max_fold = false;
  std::vector<bool> plain_min;  ///< per activation: T is Minimum of two numbers
};

FoldPlan plan(const SystemProgram::Output& out) {
  FoldPlan plan;
  bool tables_clean = true;
  for (const auto& table : out.tables)
    for (const double t : table) tables_clean = tables_clean && std::isfinite(t) && t >= 0 && !std::signbit(t);
  const std::string_view s = snorm_specs()[out.aggregation].keyword;
  plan.zero_degree = tables_clean && (s == "Maximum" || s == "AlgebraicSum");
  for (const auto& a : out.activations) {
    const std::string_view t = tnorm_specs()[a.implication].keyword;
    plan.zero_degree = plan.zero_degree && (t == "Minimum" || t == "AlgebraicProduct");
    plan.plain_min.push_back(tables_clean && t == "Minimum");
  }
  plan.max_fold = plan.zero_degree && s == "Maximum";
  return plan;
}

/// Under max_fold, two activations fold as one where they imply one table by one t-norm (see
/// degrees); a Minimum and an AlgebraicProduct of one term, from two rule blocks, do not.
bool fold_as_one(const SystemProgram::Activation& a, const SystemProgram::Activation& b) {
  return a.table == b.table && a.implication == b.implication;
}

/// Which activations the fold reads: all, or under max_fold the last of each that fold as one.
std::vector<bool> folded(const SystemProgram::Output& out) {
  std::vector<bool> read(out.activations.size(), true);
  if (!plan(out).max_fold) return read;
  for (std::size_t k = 0; k < out.activations.size(); ++k)
    for (std::size_t j = k + 1; j < out.activations.size(); ++j)
      if (fold_as_one(out.activations[j], out.activations[k])) read[k] = false;
  return read;
}

/// Samples [begin, end) and the activations folded there (`active`, one flag each).
struct SampleRun {
  std::size_t begin, end;
  std::vector<bool> active;
};

/// The runs of samples over which the same activations' tables are not all +0. Under
/// max_fold an activation adds nothing at a sample where its table is +0 (min(+0, degree)
/// and +0 · degree are +0, or NaN, and max(+0 or NaN, y) is y for y >= +0), so each run folds
/// only its own. Otherwise one run of every sample and every activation.
std::vector<SampleRun> sample_runs(const SystemProgram::Output& out) {
  const std::size_t samples = static_cast<std::size_t>(out.defuzzifier.resolution), n = out.activations.size();
  if (!plan(out).max_fold) return {SampleRun{0, samples, std::vector<bool>(n, true)}};
  std::vector<std::pair<std::size_t, std::size_t>> support;  // per activation: [first, last] nonzero, or first > last
  std::vector<std::size_t> cuts{0, samples};
  const std::vector<bool> read = folded(out);
  for (std::size_t k = 0; k < n; ++k) {
    const auto& table = out.tables[out.activations[k].table];
    std::size_t first = samples, last = 0;
    for (std::size_t i = 0; i < samples && read[k]; ++i)
      if (table[i] != 0) first = std::min(first, i), last = i;
    support.emplace_back(first, last);
    if (first <= last) cuts.insert(cuts.end(), {first, last + 1});
  }
  std::sort(cuts.begin(), cuts.end());
  cuts.erase(std::unique(cuts.begin(), cuts.end()), cuts.end());
  std::vector<SampleRun> runs;
  for (std::size_t c = 0; c + 1 < cuts.size(); ++c) {
    SampleRun run{cuts[c], cuts[c + 1], {}};
    for (const auto& [first, last] : support) run.active.push_back(first <= last && first < run.end && last >= run.begin);
    if (!runs.empty() && runs.back().active == run.active)
      runs.back().end = run.end;
    else
      runs.push_back(std::move(run));
  }
  return runs;
}

/// The samples in blocks of 16, the most lanes a vector has (AVX-512's floats), so that each
/// vector of samples lies in one block whatever the target: [begin, end) a run of whole
/// blocks (the last may end at the last sample) over which each of `outs` folds the same
/// activations, `active[n]` for outs[n] (see sample_runs).
struct BlockRun {
  std::size_t begin, end;
  std::vector<std::vector<bool>> active;
};

std::vector<BlockRun> block_runs(const SystemProgram& p, const std::vector<std::size_t>& outs) {
  constexpr std::size_t block = 16;
  const std::size_t samples = static_cast<std::size_t>(p.outputs[outs[0]].defuzzifier.resolution);  // partners' are the same
  std::vector<std::vector<SampleRun>> runs;
  for (const std::size_t o : outs) runs.push_back(sample_runs(p.outputs[o]));
  std::vector<BlockRun> blocks;
  for (std::size_t begin = 0; begin < samples; begin += block) {
    BlockRun run{begin, std::min(begin + block, samples), {}};
    for (std::size_t n = 0; n < outs.size(); ++n) {
      std::vector<bool> active(p.outputs[outs[n]].activations.size(), false);
      for (const SampleRun& r : runs[n])
        if (r.begin < run.end && r.end > run.begin)
          for (std::size_t k = 0; k < active.size(); ++k) active[k] = active[k] || r.active[k];
      run.active.push_back(std::move(active));
    }
    if (!blocks.empty() && blocks.back().active == run.active)
      blocks.back().end = run.end;
    else
      blocks.push_back(std::move(run));
  }
  return blocks;
}

/// Whether a run folds no activation: the set is +0 over it.
bool folds_nothing(const std::vector<bool>& active) { return std::none_of(active.begin(), active.end(), [](bool a) { return a; }); }

/// The defuzzifiers that scan the samples once in order, reading each sample's value and x.
bool sequential_scan(std::string_view keyword) {
  return keyword == "Centroid" || keyword == "MeanOfMaximum" || keyword == "SmallestOfMaximum" || keyword == "LargestOfMaximum";
}

/// A sequential scan in code: its running values' declarations, the step at one sample
/// (reading `y`, the set there, and `x`, the sample's x) and the result.
struct ScanCode {
  std::string start, step, result;
};

void indented(std::string& body, const std::string& lines, const std::string& indent) {
  for (std::size_t at = 0; at < lines.size(); at = lines.find('\n', at) + 1) body += indent + lines.substr(at, lines.find('\n', at) + 1 - at);
}

/// The set is a finite number at every sample, compared through a tolerance: a max_fold of
/// minimums only (each at most its table's finite value).
bool finite_set(const SystemProgram::Output& out, double tolerance) {
  const FoldPlan fold_plan = plan(out);
  return fold_plan.max_fold && std::all_of(fold_plan.plain_min.begin(), fold_plan.plain_min.end(), [](bool m) { return m; }) && tolerance > 0;
}

class SampledWriter {
 public:
  SampledWriter(const SystemProgram& p, const Spelling& spelling, SampledNeeds& needs) : p_(p), spelling_(spelling), needs_(needs) {}

  /// Two outputs' integrals: one evaluation scans both at once, the first in lane 0 and the
  /// second in lane 1 (every operation is lane by lane, so each lane's bits are as if alone);
  /// the batch, whose lanes are states, scans them one after the other.
  void paired_integral(std::string& body, Slot first, Slot second) {
    needs_.paired = true;
    const std::size_t o = p_.code[first].index, q = p_.code[second].index;
    const auto& out = p_.outputs[o];
    const auto& other = p_.outputs[q];
    const std::string_view keyword = integral_defuzzifier_specs()[out.defuzzifier.spec].keyword;
    body_line(body, "  T {}, {};", name(first), name(second));
    body_line(body, "  {{  // {}: {}; {}: {}", out.name, describe(out), other.name, describe(other));
    body_line(body, "    [[maybe_unused]] constexpr std::size_t samples = {};", out.defuzzifier.resolution);  // as in integral()
    degrees(body, out, o);
    degrees(body, other, q);
    const ScanCode both = scan(keyword, finite_set(out, p_.tolerance.epsilon), fmt::format("T{{{}, {}}}", lit(out.low), lit(other.low)),
                               fmt::format("T{{{}, {}}}", lit(out.high), lit(other.high)), "const T side_by_side");
    if (thresholds(keyword, out)) {
      body_line(body, "    if constexpr (O::width == 1 && vector_ops<wide>::width >= 4) {{  // on thresholds: {} in the first lane, {} in the second",
                out.name, other.name);
      maximum_vectors(body, {o, q}, keyword, "const T side_by_side");
      body_line(body, "      {} = side_by_side;", name(first));
      body_line(body, "      {} = T{{side_by_side[1]}};", name(second));
      body_line(body, "    }} else if constexpr (O::width == 1) {{");
    } else {
      body_line(body, "    if constexpr (O::width == 1) {{  // {} in the first lane, {} in the second", out.name, other.name);
    }
    scan_vectors(body, {o, q}, both, keyword == "Centroid");
    indented(body, both.result, "      ");
    body_line(body, "      {} = side_by_side;", name(first));
    body_line(body, "      {} = T{{side_by_side[1]}};", name(second));
    body_line(body, "    }} else {{  // one after the other");
    for (const auto& [slot, index] : {std::pair{first, o}, std::pair{second, q}}) {
      const auto& v = p_.outputs[index];
      const ScanCode code = scan(keyword, finite_set(v, p_.tolerance.epsilon), fmt::format("O::splat({})", lit(v.low)), fmt::format("O::splat({})", lit(v.high)), name(slot));
      std::string samples;
      scan_samples(samples, v, index, code, keyword == "Centroid");
      body_line(body, "      {{");
      indented(body, samples, "    ");
      indented(body, code.result, "        ");
      body_line(body, "      }}");
    }
    body_line(body, "    }}");
    body_line(body, "  }}");
  }

  void integral(std::string& body, Slot slot, std::size_t o) {
    const auto& out = p_.outputs[o];
    const Defuzzifier& d = out.defuzzifier;
    const bool fis = d.family == Defuzzifier::Family::fis;
    const std::string keyword(fis ? fis_defuzzifier_specs()[d.spec].keyword : integral_defuzzifier_specs()[d.spec].keyword);
    body_line(body, "  T {};", name(slot));
    body_line(body, "  {{  // {}: {}", out.name, describe(out));
    const std::string r = name(slot), xs = fmt::format("x{}", o);
    if (!reads_samples(out)) {  // fuzzylite takes an output's default (or previous value) where its set has no term
      body_line(body, "    {} = O::splat(nan);  // no rule concludes it: never read", r);
      body_line(body, "  }}");
      return;
    }
    // [[maybe_unused]]: a centroid whose last samples are +0 stops before them, and its runs name their ends.
    body_line(body, "    [[maybe_unused]] constexpr std::size_t samples = {};", d.resolution);
    if (!fis && !std::isfinite(out.low + out.high)) {  // fuzzylite's integral defuzzifiers give NaN over an infinite range
      body_line(body, "    {} = O::splat(nan);", r);
      body_line(body, "  }}");
      return;
    }
    if (!fis && sequential_scan(keyword)) {
      scan_one(body, out, o, keyword, r);
      body_line(body, "  }}");
      return;
    }
    sample_set(body, out, o, keyword == "Bisector");
    const auto loop = [&](const std::string& i) { body_line(body, "    for (std::size_t {0} = 0; {0} < samples; ++{0}) {{", i); };
    if (keyword == "Bisector") {
      // Fills from both ends, one sample at a time on the side with less area: the
      // side's next sample is a gather at its count.
      body_line(body, "    T left_area = O::splat(0.0), right_area = O::splat(0.0), x_left = O::splat({}), x_right = O::splat({});", lit(out.low),
                lit(out.high));
      body_line(body, "    M left = O::never(), right = O::never();  // counts: a true mask lane is -1");
      loop("k");
      body_line(body, "      const M to_left = O::le(left_area, right_area);");
      set_at(body, out, o, "y_left", "left", true, false);
      set_at(body, out, o, "y_right", "right", true, true);
      body_line(body, "      x_left = O::pick(to_left, O::gather({}, left), x_left);", xs);
      body_line(body, "      x_right = O::pick(to_left, x_right, O::gather({} + samples, right));", xs);
      body_line(body, "      left_area = O::pick(to_left, left_area + y_left, left_area);");
      body_line(body, "      right_area = O::pick(to_left, right_area, right_area + y_right);");
      body_line(body, "      left -= to_left;");
      body_line(body, "      right -= O::negate(to_left);");
      body_line(body, "    }}");
      body_line(body, "    {} = (left_area * x_right + right_area * x_left) / (left_area + right_area);", r);
    } else if (keyword == "centroid") {
      body_line(body, "    T area = O::splat(0.0), moment = O::splat(0.0);");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      area = area + y;");
      body_line(body, "      moment = moment + y * {}[i];", xs);
      body_line(body, "    }}");
      body_line(body, "    {} = O::pick(area == O::splat(0.0), O::splat({}), moment / area);", r, lit((out.low + out.high) / 2));
    } else if (keyword == "bisector") {
      body_line(body, "    T area = O::splat(0.0);");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      area = area + y;");
      body_line(body, "    }}");
      body_line(body, "    T running = O::splat(0.0), at = O::splat(samples);");
      body_line(body, "    M found = O::never();");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      running = running + y;");
      body_line(body, "      const M first = O::both(O::negate(found), running >= area / 2.0);");
      body_line(body, "      at = O::pick(first, O::splat(static_cast<scalar>(i)), at);");
      body_line(body, "      found = O::either(found, first);");
      body_line(body, "    }}");
      body_line(body, "    {} = O::pick(area == O::splat(0.0), O::splat({}), {} + {} * at);", r, lit((out.low + out.high) / 2), lit(out.low),
                lit((out.high - out.low) / (d.resolution - 1)));
    } else if (keyword == "mom" || keyword == "som" || keyword == "lom") {
      body_line(body, "    T y_max = O::splat(-inf);");
      loop("i");
      set_at(body, out, o, "y", "i", false, false);
      body_line(body, "      y_max = O::pick(y_max < y, y, y_max);");
      body_line(body, "    }}");
      if (keyword == "mom") {
        body_line(body, "    T sum = O::splat(0.0), count = O::splat(0.0);");
        loop("i");
        set_at(body, out, o, "y", "i", false, false);
        body_line(body, "      const M top = y == y_max;");
        body_line(body, "      sum = O::pick(top, sum + static_cast<scalar>(i), sum);");
        body_line(body, "      count = O::pick(top, count + 1.0, count);");
        body_line(body, "    }}");
        body_line(body, "    {} = {} + {} * sum / count;", r, lit(out.low), lit((out.high - out.low) / (d.resolution - 1)));
      } else {
        // MATLAB picks among the maxima by |x|, the first in order on a tie, from ±(2^31 - 1).
        const bool smallest = keyword == "som";
        body_line(body, "    T best = O::splat({}), at = O::splat(0.0);", smallest ? "2147483647.0" : "-2147483647.0");
        loop("i");
        set_at(body, out, o, "y", "i", false, false);
        body_line(body, "      const T magnitude = O::splat(std::fabs({}[i]));", xs);
        body_line(body, "      const M better = O::both(y == y_max, best {} magnitude);", smallest ? ">" : "<");
        body_line(body, "      best = O::pick(better, magnitude, best);");
        body_line(body, "      at = O::pick(better, O::splat(static_cast<scalar>(i)), at);");
        body_line(body, "    }}");
        body_line(body, "    {} = {} + {} * at;", r, lit(out.low), lit((out.high - out.low) / (d.resolution - 1)));
      }
    } else {
      throw CodegenError(fmt::format("defuzzifier {} has no code", keyword));
    }
    body_line(body, "  }}");
  }

 private:
  template <class... Args>
  void body_line(std::string& body, fmt::format_string<Args...> f, Args&&... args) const {
    append_line(body, spelling_, f, std::forward<Args>(args)...);
  }
  std::string lit(double v) const { return spelling_.lit(v); }
  std::array<double, 4> near_of(double v) const { return spelling_.near(v); }
  static std::string name(Slot s) { return slot_name(s); }

  /// The degree an activation enters the fold with (see FoldPlan), named once per output.
  std::string degree_of(std::size_t o, std::size_t k) const { return fmt::format("degree{}_{}", o, k); }

  /// Lines folding the set into `y` (already splat(0)) in arithmetic `ops` ("O" or "W"),
  /// `sample(table)` the table's value at this sample, `degree(k)` and `fired(k)` the
  /// activation's in that arithmetic; `indent` before each line.
  template <class Sample, class Degree, class Fired>
  void fold(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, std::string_view ops,
            std::string_view value, std::string_view indent, Sample sample, Degree degree, Fired fired, const std::vector<bool>& active = {}) {
    const FoldPlan fold_plan = plan(out);
    const auto in = [&](const std::string& text) {  // the spec's code spelled for `ops`
      std::string spelled;
      std::size_t from = 0;
      for (std::size_t at; (at = text.find("O::", from)) != std::string::npos; from = at + 1) spelled.append(text, from, at - from).append(ops);
      return spelled.append(text, from);
    };
    const auto aggregate = system_code::snorm_code(snorm_specs()[out.aggregation].keyword);
    const std::vector<bool> read = folded(out);
    bool first = true;
    for (std::size_t k = 0; k < out.activations.size(); ++k) {
      if (!read[k] || (!active.empty() && !active[k])) continue;
      const auto& a = out.activations[k];
      const std::string t = sample(fmt::format("table{}_{}", o, a.table));
      const std::string implied = fmt::format("{}_{}", y, k);
      const std::string implication = fold_plan.plain_min[k] ? fmt::format("{}::min({}, {})", ops, t, degree(k))
                                                             : in(expand(system_code::tnorm_code(tnorm_specs()[a.implication].keyword)->expression, t, degree(k)));
      body_line(body, "{}const {} {} = {};  // {}", indent, value, implied, implication, p_.terms[a.term].name);
      const std::string_view aggregation = k == 0 && !aggregate->from_zero.empty() ? aggregate->from_zero : aggregate->expression;
      // A minimum is never NaN: max(+0, the first) is the first.
      const std::string combined = !fold_plan.max_fold             ? in(expand(aggregation, y, implied))
                                   : first && fold_plan.plain_min[k] ? implied
                                                                     : fmt::format("{}::max({}, {})", ops, implied, y);
      first = false;
      if (fold_plan.zero_degree)
        body_line(body, "{}{} = {};", indent, y, combined);
      else
        body_line(body, "{}{} = {}::pick({}, {}, {});", indent, y, ops, fired(k), combined, y);
    }
  }

  /// The first phase for one evaluation: the set at every sample, a vector of samples at a
  /// time (the degrees broadcast), into set[] (and set_high[], the bisector's second grid).
  /// The batch form folds per sample instead, its lanes being states.
  void sample_set(std::string& body, const SystemProgram::Output& out, std::size_t o, bool high_grid) {
    degrees(body, out, o);
    const std::size_t padded = (static_cast<std::size_t>(out.defuzzifier.resolution) + 7) / 8 * 8;
    body_line(body, "    [[maybe_unused]] alignas(64) scalar set{}[{}];", o, padded);
    if (high_grid) body_line(body, "    [[maybe_unused]] alignas(64) scalar set_high{}[{}];", o, padded);
    body_line(body, "    if constexpr (O::width == 1) {{");
    body_line(body, "      using W = vector_ops<wide>;");
    wide_degrees(body, out, o);
    for (const bool high : {false, true}) {
      if (high && !high_grid) continue;
      body_line(body, "      for (std::size_t i = 0; i < {}; i += W::width) {{", padded);
      wide_fold(body, out, o, "y", high ? " + samples" : "");
      body_line(body, "        W::store({}{} + i, y);", high ? "set_high" : "set", o);
      body_line(body, "      }}");
    }
    body_line(body, "    }}");
  }

  /// The degrees the activations enter the fold with, where a non-fired one enters as +0.
  /// Under max_fold, activations of one term by one t-norm fold as one: max(min(t, a), min(t, b))
  /// is min(t, max(a, b)) and max(t · a, t · b) is t · max(a, b) (t >= +0, and a rounded product
  /// is monotonic; a NaN, 0 · inf, is skipped either way and would have met only +0), so the
  /// last of them carries the largest of their degrees and the others are not folded.
  void degrees(std::string& body, const SystemProgram::Output& out, std::size_t o) {
    if (!plan(out).zero_degree) return;
    const bool merged = plan(out).max_fold;
    for (std::size_t k = 0; k < out.activations.size(); ++k) {
      const auto& a = out.activations[k];
      const std::string kept = fmt::format("O::keep({}, {})", name(a.fired), name(a.degree));
      std::size_t same = k;  // the activation before this one that folds with it, if any
      for (std::size_t j = 0; j < k; ++j)
        if (merged && fold_as_one(out.activations[j], a)) same = j;
      if (same == k)
        body_line(body, "    const T {} = {};", degree_of(o, k), kept);
      else
        body_line(body, "    const T {} = O::max({}, {});  // {} again", degree_of(o, k), degree_of(o, same), kept, p_.terms[a.term].name);
    }
  }

  /// For one evaluation's fold a vector of samples at a time (in W, declared here): each
  /// degree (and mask) in every lane.
  void wide_degrees(std::string& body, const SystemProgram::Output& out, std::size_t o) {
    const FoldPlan fold_plan = plan(out);
    const std::vector<bool> read = folded(out);
    for (std::size_t k = 0; k < out.activations.size(); ++k) {
      if (!read[k]) continue;
      const auto& a = out.activations[k];
      body_line(body, "      const typename W::value {} = W::splat({}[0]);", wide_degree(o, k), fold_plan.zero_degree ? degree_of(o, k) : name(a.degree));
      if (!fold_plan.zero_degree) body_line(body, "      const typename W::mask {} = typename W::mask{{}} + {}[0];", wide_fired(o, k), name(a.fired));
    }
  }
  /// The terms of the activations `active` flags, for a run's comment.
  std::string term_names(const SystemProgram::Output& out, const std::vector<bool>& active) const {
    std::vector<std::string> names;
    for (std::size_t k = 0; k < active.size(); ++k)
      if (active[k]) names.push_back(p_.terms[out.activations[k].term].name);
    return names.empty() ? "every term is +0" : fmt::format("{}", fmt::join(names, ", "));
  }
  std::string wide_degree(std::size_t o, std::size_t k) const { return fmt::format("w_degree{}_{}", o, k); }
  std::string wide_fired(std::size_t o, std::size_t k) const { return fmt::format("w_fired{}_{}", o, k); }

  /// `y`, the set at the W::width samples from i (of the grid `offset` further on), folding
  /// the activations `active` flags (all where empty).
  void wide_fold(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, const std::string& offset,
                 const std::vector<bool>& active = {}) {
    body_line(body, "        typename W::value {} = W::splat(0.0);", y);
    fold(
        body, out, o, y, "W", "typename W::value", "        ", [&](const std::string& table) { return fmt::format("W::load({}{} + i)", table, offset); },
        [&](std::size_t k) { return wide_degree(o, k); }, [&](std::size_t k) { return wide_fired(o, k); }, active);
  }

  /// `y`, the set at sample `index` (an integer mask-lane count when `gathered`), in O:
  /// from set[] for one evaluation, folded here for the batch.
  void set_at(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, const std::string& index, bool gathered,
              bool high) {
    const std::string array = fmt::format("{}{}", high ? "set_high" : "set", o);
    body_line(body, "      T {};", y);
    body_line(body, "      if constexpr (O::width == 1) {{");
    body_line(body, "        {} = {};", y, gathered ? fmt::format("O::gather({}, {})", array, index) : fmt::format("O::broadcast({} + {})", array, index));
    body_line(body, "      }} else {{");
    body_line(body, "        {} = O::splat(0.0);", y);
    lane_fold(body, out, o, y, "        ", [&](const std::string& table) {
      const std::string at = fmt::format("{}{}", table, high ? " + samples" : "");
      return gathered ? fmt::format("O::gather({}, {})", at, index) : fmt::format("O::broadcast({} + {})", at, index);
    });
    body_line(body, "      }}");
  }

  /// `y` folded in O (its lanes states), `sample(table)` reading each table at the sample.
  template <class Sample>
  void lane_fold(std::string& body, const SystemProgram::Output& out, std::size_t o, const std::string& y, std::string_view indent, Sample sample,
                 const std::vector<bool>& active = {}) {
    const FoldPlan fold_plan = plan(out);
    fold(
        body, out, o, y, "O", "T", indent, sample, [&](std::size_t k) { return fold_plan.zero_degree ? degree_of(o, k) : name(out.activations[k].degree); },
        [&](std::size_t k) { return name(out.activations[k].fired); }, active);
  }

  /// The scan `keyword` does, its result into `r`; `low` and `high` are the range's ends in T.
  /// `lanes_free`: one output in one evaluation, whose second lane the centroid may use.
  ScanCode scan(std::string_view keyword, bool finite, const std::string& low, const std::string& high, const std::string& r,
                bool lanes_free = false) {
    ScanCode c;
    if (keyword == "Centroid" && lanes_free) {  // the same two sums, one vector addition a sample (y * 1.0 is y)
      body_line(c.start, "T sums = O::splat(0.0);  // the moment in the first lane, the area in the second");
      body_line(c.step, "sums = sums + y * T{{x[0], 1.0}};");
      body_line(c.result, "{} = T{{sums[0] / sums[1]}};", r);
    } else if (keyword == "Centroid") {
      body_line(c.start, "T area = O::splat(0.0), moment = O::splat(0.0);");
      body_line(c.step, "moment = moment + y * x;");
      body_line(c.step, "area = area + y;");
      body_line(c.result, "{} = moment / area;", r);
    } else if (keyword == "SmallestOfMaximum" || keyword == "LargestOfMaximum") {
      const bool smallest = keyword == "SmallestOfMaximum";
      // gt(y, y_max) and ge(y, y_max); on finite numbers d >= e and d > -e, d = y - y_max
      const std::string higher = !finite ? fmt::format("O::{}(y, y_max)", smallest ? "gt" : "ge")
                                         : (smallest ? "(y - y_max) >= O::splat(tolerance)" : "(y - y_max) > O::splat(-tolerance)");
      body_line(c.start, "T y_max = O::splat(-1.0), x_at = {};", smallest ? low : high);
      body_line(c.step, "const M higher = {};", higher);
      body_line(c.step, "x_at = O::pick(higher, x, x_at);");
      body_line(c.step, "y_max = O::pick(higher, y, y_max);");
      body_line(c.result, "{} = x_at;", r);
    } else {  // MeanOfMaximum
      body_line(c.start, "T y_max = O::splat(-1.0), x_smallest = {}, x_largest = {};", low, high);
      std::string moves, plateau;  // where x_largest moves to x; same_plateau's next value
      if (finite) {
        // The set is a finite number at every sample, so with d = y - y_max computed once
        // fuzzylite's three tests are d >= e (gt), |d| < e (eq) and d <= -e (lt), exclusive
        // (an infinite d is gt or lt). Then the plateau goes on where gt, or where it was on
        // and not lt (d > -e), and ends where lt: it is on exactly where fuzzylite moves x_largest.
        body_line(c.start, "M same_plateau = O::never();  // on the first plateau at the maximum");
        body_line(c.step, "const T d = y - y_max;");
        body_line(c.step, "const M higher = d >= O::splat(tolerance);");
        body_line(c.step, "const M on = O::either(higher, O::both(same_plateau, d > O::splat(-tolerance)));");
        moves = "on";
        plateau = "on";
      } else {
        body_line(c.start, "T same_plateau = O::splat(0.0);  // 1 while on the first plateau at the maximum (a value: GCC splits loop-carried masks)");
        body_line(c.step, "const M higher = O::gt(y, y_max);");
        body_line(c.step, "const M level = O::both(O::negate(higher), O::both(same_plateau > O::splat(0.5), O::eq(y, y_max)));");
        body_line(c.step, "const M lower = O::both(O::negate(O::either(higher, level)), O::lt(y, y_max));");
        moves = "O::either(higher, level)";
        plateau = "O::pick(higher, O::splat(1.0), O::pick(lower, O::splat(0.0), same_plateau))";
      }
      body_line(c.step, "x_smallest = O::pick(higher, x, x_smallest);");
      body_line(c.step, "x_largest = O::pick({}, x, x_largest);", moves);
      body_line(c.step, "y_max = O::pick(higher, y, y_max);");
      body_line(c.step, "same_plateau = {};", plateau);
      body_line(c.result, "{} = 0.5 * (x_largest + x_smallest);", r);
    }
    return c;
  }

  /// One evaluation's scan of one output (`outs` = {o}) or of two side by side in its two
  /// lanes: each vector of W::width samples is folded, then stepped through sample by sample
  /// in order, so the folds run beside the scan's chain rather than before it (a whole set
  /// first and then the scan took up to 1.5 times as long). Each run of blocks folds only its
  /// activations, and a centroid skips the runs where the set is +0 (as scan_samples).
  void scan_vectors(std::string& body, const std::vector<std::size_t>& outs, const ScanCode& code, bool centroid) {
    body_line(body, "      using W = vector_ops<wide>;");
    for (const std::size_t o : outs) wide_degrees(body, p_.outputs[o], o);
    indented(body, code.start, "      ");
    vectors_then_samples(
        body, outs, centroid,
        [&](const BlockRun& run) {
          for (std::size_t n = 0; n < outs.size(); ++n) wide_fold(body, p_.outputs[outs[n]], outs[n], fmt::format("set{}", outs[n]), "", run.active[n]);
        },
        [&] {
          if (outs.size() == 1) {
            body_line(body, "          const T y = O::splat(set{}[j]), x = O::broadcast(x{} + i + j);", outs[0], outs[0]);
          } else {
            body_line(body, "          const T y{{set{}[j], set{}[j]}}, x = O::pair(x{} + i + j, x{} + i + j);", outs[0], outs[1], outs[0], outs[1]);
          }
          indented(body, code.step, "          ");
        });
  }

  /// The samples W::width at a time: whole vectors from i, then the rest (if any) at i = whole,
  /// one loop for each run of blocks of `outs` (block_runs; one loop over all where there is one
  /// run), none for a run where no activation folds and `skip_empty`. For each vector `fold`
  /// writes its code for its run, then `step` that of each of its samples, i + j, in order
  /// (unrolled).
  template <class Fold, class Step>
  void vectors_then_samples(std::string& body, const std::vector<std::size_t>& outs, bool skip_empty, Fold fold, Step step) {
    const std::vector<BlockRun> runs = block_runs(p_, outs);
    for (const BlockRun& run : runs) {
      if (skip_empty && std::all_of(run.active.begin(), run.active.end(), folds_nothing)) continue;
      std::vector<std::string> folded_terms;
      for (std::size_t n = 0; n < outs.size(); ++n) folded_terms.push_back(term_names(p_.outputs[outs[n]], run.active[n]));
      const bool last = &run == &runs.back();
      if (last)  // only the last run's loops read it
        body_line(body, "      constexpr std::size_t whole = samples / W::width * W::width;  // the samples in whole vectors; the rest after");
      const std::string comment = runs.size() == 1 ? "" : fmt::format("  // {}", fmt::join(folded_terms, "; "));
      for (const bool rest : {false, true}) {
        if (rest && !last) continue;
        if (rest) {
          body_line(body, "      if constexpr (whole < samples) {{");
          body_line(body, "        constexpr std::size_t i = whole;");
        } else {
          body_line(body, "      for (std::size_t i = {}; i < {}; i += W::width) {{{}", run.begin, last ? "whole" : std::to_string(run.end), comment);
        }
        fold(run);
        body_line(body, "#pragma GCC unroll 16");
        body_line(body, "        for (std::size_t j = 0; j < {}; ++j) {{", rest ? "samples - whole" : "W::width");
        step();
        body_line(body, "        }}");
        body_line(body, "      }}");
      }
    }
  }

  /// One evaluation's smallest, largest or mean of maximum over finite sets (`outs` = {o}, or
  /// two side by side in the two lanes), into `r`, on thresholds: over a maximum of minimums
  /// from +0 (a number >= -0.0 at every sample) fuzzylite's gt(y, y_max) is y >= above_max,
  /// the least value gt of y_max, and gt(y_max, y) is y_max >= above, y's own (O::gt_from,
  /// computed a vector of samples at a time beside the scan). So the chain from one sample to
  /// the next is a comparison and a select, where with d = y - y_max it was a subtraction more.
  /// The scan carries only the maximum (and its threshold) and `last`, the last sample where it
  /// moved: that is where x_smallest moves, and the largest of maximum's x_largest. For the
  /// mean, x_largest then runs on over the plateau from `last` up to the first sample lt the
  /// maximum, and that one is found afterwards from the thresholds kept in `above_at`.
  void maximum_vectors(std::string& body, const std::vector<std::size_t>& outs, std::string_view keyword, const std::string& r) {
    const bool mean = keyword == "MeanOfMaximum", largest = keyword == "LargestOfMaximum";
    needs_.thresholds = true;
    body_line(body, "      using W = vector_ops<wide>;");
    for (const std::size_t o : outs) wide_degrees(body, p_.outputs[o], o);
    if (largest)
      body_line(body, "      T y_max = O::splat(-1.0), last = O::splat(0.0);  // last: the last sample where ge(y, y_max)");
    else
      body_line(body, "      T above_max = O::splat({}), {}last = O::splat(0.0);  // the least value gt(value, y_max); the last sample where gt(y, y_max)",
                lit(near_of(-1.0)[3]), mean ? "y_max = O::splat(-1.0), " : "");
    body_line(body, "      T sample = O::splat(0.0);  // the sample's number, counted beside the scan");
    for (const std::size_t o : outs) {  // read back a sample at a time: loads, where taking lanes out of vectors took shuffles
      body_line(body, "      scalar set_at{}[samples + W::width];", o);
      body_line(body, "      scalar above_at{}[samples + W::width];  // each sample's least value gt(value, y)", o);
    }
    vectors_then_samples(
        body, outs, false,
        [&](const BlockRun& run) {
          for (std::size_t n = 0; n < outs.size(); ++n) {
            const std::size_t o = outs[n];
            wide_fold(body, p_.outputs[o], o, fmt::format("set{}", o), "", run.active[n]);
            body_line(body, "        W::store(set_at{0} + i, set{0});", o);
            body_line(body, "        W::store(above_at{0} + i, W::gt_from(set{0}));", o);
          }
        },
        [&] {
          if (outs.size() == 1)
            body_line(body, "          const T y = O::splat(set_at{0}[i + j]), above = O::splat(above_at{0}[i + j]);", outs[0]);
          else
            body_line(body, "          const T y = O::pair(set_at{0} + i + j, set_at{1} + i + j), above = O::pair(above_at{0} + i + j, above_at{1} + i + j);", outs[0],
                      outs[1]);
          if (largest) {
            body_line(body, "          const M higher = y_max < above;");
          } else {
            body_line(body, "          const M higher = y >= above_max;");
            body_line(body, "          above_max = O::pick(higher, above, above_max);");
          }
          if (largest || mean) body_line(body, "          y_max = O::pick(higher, y, y_max);");  // the smallest needs only `last`
          body_line(body, "          last = O::pick(higher, sample, last);");
          body_line(body, "          sample = sample + O::splat(1.0);");
        });
    std::vector<std::string> smallest, largest_x;
    for (std::size_t k = 0; k < outs.size(); ++k) {
      const std::size_t o = outs[k];
      smallest.push_back(fmt::format("x{}[std::ptrdiff_t(last[{}])]", o, k));  // (a signed conversion: no branch)
      if (!mean) continue;
      // The plateau's end: the first sample after `last` that is lt(y, y_max), or past the last.
      body_line(body, "      std::ptrdiff_t end{} = samples;", o);
      body_line(body, "      {{");
      body_line(body, "        const typename W::value top = W::splat(y_max[{0}]), from = W::splat(last[{0}]), none = W::splat(scalar(samples));", k);
      body_line(body, "        typename W::value first = none, at = W::load(lane_numbers);  // a lane past the samples reads as samples or more");
      body_line(body, "        for (std::size_t i = 0; i < samples; i += W::width) {{");
      body_line(body, "          first = W::min(first, W::pick(W::both(at > from, top >= W::load(above_at{} + i)), at, none));", o);
      body_line(body, "          at = at + W::splat(scalar(W::width));");
      body_line(body, "        }}");
      body_line(body, "        scalar lowest = first[0];");
      body_line(body, "        for (std::size_t k = 1; k < W::width; ++k) lowest = lowest < first[k] ? lowest : first[k];");
      body_line(body, "        end{} = std::ptrdiff_t(lowest);", o);
      body_line(body, "      }}");
      largest_x.push_back(fmt::format("x{}[end{} - 1]", o, o));
    }
    if (mean) {
      needs_.lane_numbers = true;
      body_line(body, "      {} = 0.5 * (T{{{}}} + T{{{}}});", r, fmt::join(largest_x, ", "), fmt::join(smallest, ", "));
    } else {
      body_line(body, "      {} = T{{{}}};", r, fmt::join(smallest, ", "));
    }
  }

  /// The batch's scan of one output: its lanes are states, so the set is folded sample by
  /// sample, over each run of samples only the activations whose tables are not +0 there. A
  /// centroid skips the samples where the set is +0: the area and moment (never -0, the
  /// samples' x finite) stay as they are.
  void scan_samples(std::string& body, const SystemProgram::Output& out, std::size_t o, const ScanCode& code, bool centroid) {
    indented(body, code.start, "    ");
    const std::vector<SampleRun> runs = sample_runs(out);
    for (const SampleRun& run : runs) {
      if (centroid && folds_nothing(run.active)) continue;
      if (runs.size() == 1 && std::all_of(run.active.begin(), run.active.end(), [](bool a) { return a; }))
        body_line(body, "    for (std::size_t i = 0; i < samples; ++i) {{");
      else
        body_line(body, "    for (std::size_t i = {}; i < {}; ++i) {{  // {}", run.begin, run.end, term_names(out, run.active));
      body_line(body, "      T y = O::splat(0.0);");
      lane_fold(body, out, o, "y", "      ", [](const std::string& table) { return fmt::format("O::broadcast({} + i)", table); }, run.active);
      body_line(body, "      const T x = O::broadcast(x{} + i);", o);
      indented(body, code.step, "      ");
      body_line(body, "    }}");
    }
  }

  /// A sequential scan of one output.
  void scan_one(std::string& body, const SystemProgram::Output& out, std::size_t o, std::string_view keyword, const std::string& r) {
    const std::string low = fmt::format("O::splat({})", lit(out.low)), high = fmt::format("O::splat({})", lit(out.high));
    const ScanCode code = scan(keyword, finite_set(out, p_.tolerance.epsilon), low, high, r), one = scan(keyword, finite_set(out, p_.tolerance.epsilon), low, high, r, true);
    degrees(body, out, o);
    if (thresholds(keyword, out)) {
      body_line(body, "    if constexpr (O::width == 1 && vector_ops<wide>::width >= 4) {{  // on thresholds (gt_from); with two lanes the plain scan");
      maximum_vectors(body, {o}, keyword, r);
      body_line(body, "    }} else if constexpr (O::width == 1) {{");
    } else {
      body_line(body, "    if constexpr (O::width == 1) {{");
    }
    scan_vectors(body, {o}, one, keyword == "Centroid");
    indented(body, one.result, "      ");
    body_line(body, "    }} else {{");
    std::string samples;
    scan_samples(samples, out, o, code, keyword == "Centroid");
    indented(body, samples, "  ");
    indented(body, code.result, "      ");
    body_line(body, "    }}");
  }

  /// Whether one evaluation scans for the maximum on thresholds (maximum_vectors) where the
  /// vectors are wide: it takes more operations a sample than the plain scan but fewer on its
  /// chain, which pays with four lanes or more (Laundry 12-16% faster with AVX-512) and not with
  /// SSE2's two (22% slower), which keep the plain scan.
  bool thresholds(std::string_view keyword, const SystemProgram::Output& out) const {
    return finite_set(out, p_.tolerance.epsilon) && sequential_scan(keyword) && keyword != "Centroid";
  }

  const SystemProgram& p_;
  const Spelling& spelling_;
  SampledNeeds& needs_;
};

}  // namespace

/// For each defuzzify slot, a later one it shares one evaluation's two lanes with (or
/// no_partner): both outputs scanned the same way over as many samples, and the later one's
/// activations ready at the first. Laundry's two 500-sample means of maximum, one chain.
std::vector<Slot> integral_partners(const SystemProgram& p) {
  std::vector<Slot> partner(p.code.size(), no_partner);
  std::vector<bool> taken(p.code.size(), false);
  const auto scanned = [&](std::size_t o) -> std::string_view {
    const Defuzzifier& d = p.outputs[o].defuzzifier;
    if (d.family != Defuzzifier::Family::integral || !reads_samples(p.outputs[o]) || !std::isfinite(p.outputs[o].low + p.outputs[o].high)) return {};
    const std::string_view keyword = integral_defuzzifier_specs()[d.spec].keyword;
    return sequential_scan(keyword) ? keyword : std::string_view{};
  };
  for (std::size_t a = 0; a < p.code.size(); ++a) {
    if (p.code[a].op != Op::defuzzify || taken[a] || scanned(p.code[a].index).empty()) continue;
    const auto& first = p.outputs[p.code[a].index];
    for (std::size_t b = a + 1; b < p.code.size(); ++b) {
      if (p.code[b].op != Op::defuzzify || taken[b]) continue;
      const auto& second = p.outputs[p.code[b].index];
      bool ready = true;
      for (const auto& act : second.activations) ready = ready && act.degree < a && act.fired < a;
      if (ready && scanned(p.code[b].index) == scanned(p.code[a].index) && second.defuzzifier.resolution == first.defuzzifier.resolution &&
          finite_set(second, p.tolerance.epsilon) == finite_set(first, p.tolerance.epsilon)) {
        partner[a] = static_cast<Slot>(b);
        taken[a] = taken[b] = true;
        break;
      }
    }
  }
  return partner;
}

void write_integral(std::string& body, const SystemProgram& p, const Spelling& spelling, SampledNeeds& needs, Slot slot) {
  SampledWriter(p, spelling, needs).integral(body, slot, p.code[slot].index);
}

void write_paired_integral(std::string& body, const SystemProgram& p, const Spelling& spelling, SampledNeeds& needs, Slot first, Slot second) {
  SampledWriter(p, spelling, needs).paired_integral(body, first, second);
}

}  // namespace fuzzy::system_code
