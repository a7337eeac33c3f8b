// The SPI rule learner: an experience window, a table of rules with exact incremental statistics, and an
// amortised semantic-probabilistic-inference search that runs in bounded slices.
//
// Use, once per control cycle: add_sample() for each sample of the previous cycle, learn_slice() once, then
// decide(). A Learner made for neuron j keeps only the rules that can apply to j (no P, or P = j; every X on
// an input j has, with a level j's quantizer produces; Y in j's alphabet); one made for kAllNeurons keeps all.
// Statistics always come from the pooled window: common rules from every neuron's samples, specific ones
// from j's own.
//
// Search. The table starts with the roots (y=c). A resumable generator walks the table forever; at each rule
// it re-tests the rule (dropping it when it is no longer a law, unless it is a base rule) and, if the rule is
// refinable (length < d0, or a law of length < d_max), enumerates its refinements: the rule plus one P or X
// predicate it lacks. A refinement already in the table is skipped (it is tested at its own place); an unseen one
// joins a batch. A full batch is evaluated by a backfill scan of the window, oldest first, while add_sample()
// keeps the batch exact (samples entering during the scan are added, samples leaving are subtracted if the
// scan had counted them, and skipped otherwise). After the scan each candidate is tested; laws and rules
// shorter than d0 are stored. A full pass of the generator over the table is a cycle; a cycle that changed
// nothing sets converged().
//
// Work units (work_units.hpp, docs/learner.md) are about 8 Cortex-M4 instructions each, whatever the step.
// learn_slice() stops as soon as it has spent its budget, so it spends at most budget - 1 + max_step_units().
// Its budget is slice_budget minus the units add_sample() spent since the previous slice (with
// LearnerParams::sample_work_in_budget, the default), but never less than a quarter of slice_budget: so a
// control cycle (its samples and its slice) costs about slice_budget units however big the table grows, until
// the samples alone need more than three quarters of it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/counters.hpp"
#include "firmware/core/decision.hpp"
#include "firmware/core/law_test.hpp"
#include "firmware/core/premise.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/rule.hpp"
#include "firmware/core/sample.hpp"
#include "firmware/core/stats.hpp"
#include "firmware/core/window.hpp"

namespace vertebra::core {

inline constexpr std::uint8_t kAllNeurons = 0xFF;

enum class SampleStatus : std::uint8_t {
  kOk,
  kNotConfigured,
  kBadNeuron,   // neuron index outside the network
  kBadOutput,   // output outside the neuron's alphabet
  kBadLevel,    // a level outside its quantizer's range, or a level for an input the neuron does not have
};

// Why restore_rule() refused a rule.
enum class RestoreStatus : std::uint8_t {
  kOk,
  kNotConfigured,
  kWindowNotEmpty,  // restoring is for a learner that has no samples yet (see restore_rule())
  kNotApplicable,   // the rule cannot apply to this learner's neuron(s): bad neuron, level or output
  kTooLong,         // longer than d_max
  kNotALaw,         // a rule of length >= d0 that is not a law (the table keeps only laws there)
  kDuplicate,       // already restored (roots are not duplicates: restoring one sets its law flag)
  kTableFull,
};

template <class Cap>
class Learner {
 public:
  using Entry = RuleEntry<Cap>;
  using Slot = typename Window<Cap>::Slot;

  // Validates both objects and (re)starts the learner empty: window, table (roots only), counters.
  ConfigStatus configure(const NetworkConfig<Cap>& net, const LearnerParams& params, std::uint8_t own_neuron) {
    configured_ = false;
    const ConfigStatus status = net.validate();
    if (!status.ok()) return status;
    return configure(net.shape(), params, own_neuron);
  }

  // The same from the network's shape alone (its quantizers validated by whoever holds them).
  ConfigStatus configure(const NetworkShape<Cap>& net, const LearnerParams& params, std::uint8_t own_neuron) {
    configured_ = false;
    ConfigStatus status = net.validate();
    if (!status.ok()) return status;
    status = validate<Cap>(params);
    if (!status.ok()) return status;
    if (own_neuron != kAllNeurons && own_neuron >= net.neurons) return {ConfigError::kBadNeuron, own_neuron};
    status = law_.configure(params.test, params.alpha, params.min_support);
    if (!status.ok()) return status;

    params_ = params;
    own_ = own_neuron;
    neurons_ = net.neurons;
    reward_scale_ = net.reward_scale;
    max_outputs_ = 0;
    max_levels_.fill(0);
    for (std::uint8_t j = 0; j < neurons_; ++j) {
      shape_[j].outputs = net.neuron[j].outputs;
      for (std::size_t k = 0; k < Cap::kInputs; ++k) {
        shape_[j].levels[k] = net.neuron[j].levels[k];
        if (module() && j != own_) continue;
        if (shape_[j].levels[k] > max_levels_[k]) max_levels_[k] = shape_[j].levels[k];
      }
      if ((!module() || j == own_) && shape_[j].outputs > max_outputs_) max_outputs_ = shape_[j].outputs;
    }
    if (base_rule_bound() > Cap::kRules) return {ConfigError::kTableTooSmall};

    exploration_threshold_ = Rng::probability_threshold(params.exploration);
    window_.reset(params.window == 0 ? static_cast<std::uint32_t>(Cap::kWindow) : params.window);
    global_ = Stats{};
    counters_ = Counters{};
    size_ = 0;
    batch_size_ = 0;
    phase_ = Phase::kGenerating;
    finalize_index_ = 0;
    gen_slot_ = 0;
    gen_visited_ = false;
    cycle_end_pending_ = false;
    changes_ = 0;
    converged_ = false;
    pending_sample_units_ = 0;
    for (std::uint8_t c = 0; c < max_outputs_; ++c) {
      Entry root;
      root.output = c;
      root.flags = Entry::kBase;
      if (applicable_somewhere(root)) table_[size_++] = root;
    }
    configured_ = true;
    return {};
  }

  bool configured() const { return configured_; }

  // Changes the parameters of a running learner (a service write) without forgetting the window or the rules:
  // the law test, exploration and search depths apply from the next slice; the window size cannot change
  // (params.window must equal the current one, or 0 for the capacity). Invalid parameters change nothing.
  // The batch in progress is abandoned (its candidates come round again), rules longer than the changed d_max are
  // removed, and the base flags follow the changed d0. Cost: one pass over the table, plus LawTest::configure().
  ConfigStatus set_params(const LearnerParams& params) {
    if (!configured_) return {ConfigError::kNotConfigured};
    ConfigStatus status = validate<Cap>(params);
    if (!status.ok()) return status;
    const std::uint32_t window = params.window == 0 ? static_cast<std::uint32_t>(Cap::kWindow) : params.window;
    if (window != window_.capacity()) return {ConfigError::kBadWindow};
    const LearnerParams previous = params_;
    params_ = params;
    if (base_rule_bound() > Cap::kRules) {
      params_ = previous;
      return {ConfigError::kTableTooSmall};
    }
    LawTest law = law_;
    status = law.configure(params.test, params.alpha, params.min_support);
    if (!status.ok()) {
      params_ = previous;
      return status;
    }
    law_ = law;
    exploration_threshold_ = Rng::probability_threshold(params.exploration);
    for (std::uint16_t i = 0; i < size_;) {
      Entry& e = table_[i];
      const std::uint8_t length = e.length();
      if (length > params_.d_max && length > 1) {
        remove(i);
        continue;
      }
      const bool base = length < params_.d0 || length == 1;
      e.flags = static_cast<std::uint8_t>(base ? (e.flags | Entry::kBase) : (e.flags & ~Entry::kBase));
      ++i;
    }
    batch_size_ = 0;
    finalize_index_ = 0;
    phase_ = Phase::kGenerating;
    cycle_end_pending_ = false;
    gen_slot_ = 0;
    gen_visited_ = false;
    changes_ = 1;  // the table may have changed: no convergence before a further full cycle
    converged_ = false;
    return {};
  }

  // Adds one sample (evicting the oldest when the window is full) and updates every statistic it belongs to.
  // Cost: kUnitsPerSampleBookkeeping plus one pass over the table and the batch for the eviction and one for the
  // insertion (work_units.hpp), counted in Counters::sample_units and taken out of the next slice's budget.
  SampleStatus add_sample(const Sample<Cap>& s) {
    if (!configured_) return SampleStatus::kNotConfigured;
    return insert(s, false, false);
  }

  // add_sample() for a sample of a saved window (restore_rule()), with the Fisher "high" flag it had then
  // (window_high()): against the mean of the samples replayed before it, it could come out otherwise.
  SampleStatus restore_sample(const Sample<Cap>& s, bool is_high) {
    if (!configured_) return SampleStatus::kNotConfigured;
    return insert(s, true, is_high);
  }

  // One bounded piece of the search. Returns the units spent (< slice_budget + max_step_units(); see the top).
  std::uint32_t learn_slice() {
    if (!configured_) return 0;
    std::uint32_t units = 0;
    const std::uint32_t budget = slice_budget_now();
    pending_sample_units_ = 0;
    while (units < budget) {
      if (phase_ == Phase::kScanning) {
        scan(units, budget);
        continue;
      }
      if (phase_ == Phase::kFinalizing) {
        if (finalize_index_ < batch_size_) {
          finalize(batch_[finalize_index_], units);
          ++finalize_index_;
        } else {
          batch_size_ = 0;
          finalize_index_ = 0;
          phase_ = Phase::kGenerating;
          units += kUnitsPerPhaseStep;
        }
        continue;
      }
      if (cycle_end_pending_) {
        close_cycle(units);
        continue;
      }
      Entry candidate;
      switch (generator_step(candidate, units)) {
        case Step::kCandidate: queue(candidate, units); break;
        case Step::kWrapped:
          if (batch_size_ > 0) {
            start_scan();
            cycle_end_pending_ = true;
          } else {
            close_cycle(units);
          }
          break;
        case Step::kBusy: break;
      }
    }
    ++counters_.slices;
    counters_.units += units;
    return units;
  }

  // The output for neuron `neuron` seeing `levels`, by params.decision:
  // - kBestLaw (the seed): the applicable law with the highest estimate;
  // - kOptimistic: the applicable law or base rule with the highest bound estimate + optimism * sd / sqrt(n)
  //   (upper_bound_raw), a rule with fewer than 2 samples before any other. The base rules of length < d0 are
  //   every output in every context up to d0 - 1 predicates, so this compares the outputs within the neuron's
  //   context, including those no law speaks for yet; the bonus shrinks as a rule's support grows, so with a
  //   large window it tends to the seed's choice.
  // A rule must also have min_decision_length predicates and min_decision_inputs X predicates. Ties: kBestLaw,
  // larger support, lower output index, smaller premise bytes; kOptimistic, the earlier rule in the table (whose
  // order the search's insertions and removals shuffle, so no output is favoured; docs/learning.md). With no
  // candidate, or with probability `exploration`, a uniformly random output. Draws one number for exploration
  // and one more when the output is random. Cost: one pass over the table.
  Decision<Cap> decide(std::uint8_t neuron, const Levels<Cap>& levels, Rng& rng) {
    Decision<Cap> d;
    if (!configured_ || neuron >= neurons_) return d;
    d.valid = true;
    ++counters_.decisions;
    const std::uint8_t outputs = shape_[neuron].outputs;
    const bool explore = rng.chance(exploration_threshold_);
    if (explore) {
      d.output = static_cast<std::uint8_t>(rng.below(outputs));
      d.random = true;
      d.explored = true;
      ++counters_.decisions_explored;
      return d;
    }
    const bool optimistic = params_.decision == DecisionRule::kOptimistic;
    std::uint16_t best = kNoRule;
    bool best_untried = false;
    float best_bound = 0.0f;
    for (std::uint16_t i = 0; i < size_; ++i) {
      const Entry& e = table_[i];
      if (!may_decide(e, optimistic) || !applies(e, neuron, levels, outputs)) continue;
      if (!optimistic) {
        if (best == kNoRule || better(e, table_[best])) best = i;
        continue;
      }
      // Fewer than 2 samples: no spread to bound, so the rule is tried before any rule that has one. Among
      // equals the earlier rule stays.
      const bool untried = e.own.n < 2;
      const float bound = untried ? 0.0f : upper_bound_raw(e.own, params_.optimism);
      const bool wins = best == kNoRule || (untried ? !best_untried : (!best_untried && bound > best_bound));
      if (!wins) continue;
      best = i;
      best_untried = untried;
      best_bound = bound;
    }
    if (best == kNoRule) {
      d.output = static_cast<std::uint8_t>(rng.below(outputs));
      d.random = true;
      ++counters_.decisions_no_rule;
      return d;
    }
    const Entry& e = table_[best];
    d.output = e.output;
    d.rule = best;
    d.premise = e.premise();
    d.stats = e.own;
    d.specific = e.key[0] != kNone;
    d.law = e.law();
    if (d.specific) {
      ++counters_.decisions_specific;
    } else {
      ++counters_.decisions_common;
    }
    if (!d.law) ++counters_.decisions_base;
    return d;
  }

  // Restores one rule of a saved learner (firmware/app/learner_image.hpp): the rule joins the table with its law
  // flag, as if the search had found it. Only while the window is empty, i.e. right after configure(): the saved
  // samples, added afterwards with restore_sample(), then give every rule exact statistics, and the generator re-tests
  // the rules on them as it walks the table. The learner must be configured as the saved one was.
  RestoreStatus restore_rule(const Premise<Cap>& premise, bool law) {
    if (!configured_) return RestoreStatus::kNotConfigured;
    if (window_.size() != 0) return RestoreStatus::kWindowNotEmpty;
    const Entry e = Entry::from_premise(premise);
    if (premise.neuron != kNone && premise.neuron >= neurons_) return RestoreStatus::kNotApplicable;
    if (!applicable_somewhere(e)) return RestoreStatus::kNotApplicable;
    const std::uint8_t length = e.length();
    if (length > params_.d_max && length > 1) return RestoreStatus::kTooLong;
    const bool base = length < params_.d0 || length == 1;
    if (!base && !law) return RestoreStatus::kNotALaw;
    const std::uint16_t existing = find_entry(e);
    Entry* target = nullptr;
    if (existing != kNoRule) {
      if (!table_[existing].base() || length != 1) return RestoreStatus::kDuplicate;
      target = &table_[existing];
    } else {
      if (size_ >= Cap::kRules) return RestoreStatus::kTableFull;
      table_[size_] = e;
      target = &table_[size_++];
    }
    target->flags = static_cast<std::uint8_t>((law ? Entry::kLaw : 0u) | (base ? Entry::kBase : 0u));
    ++changes_;
    converged_ = false;
    return RestoreStatus::kOk;
  }

  // --- Inspection -------------------------------------------------------------------------------------------
  std::size_t rule_count() const { return size_; }
  RuleInfo<Cap> rule(std::size_t index) const {
    RuleInfo<Cap> info;
    if (index >= size_) return info;
    const Entry& e = table_[index];
    info.premise = e.premise();
    info.stats = e.own;
    info.law = e.law();
    info.base = e.base();
    info.length = e.length();
    return info;
  }
  // The stored form of a rule, with its sub-rule statistics (for tests and diagnostics).
  const Entry& entry(std::size_t index) const { return table_[index < size_ ? index : 0]; }
  // Table index of the rule with this premise, or kNoRule.
  std::uint16_t find(const Premise<Cap>& p) const { return find_entry(Entry::from_premise(p)); }
  // The p-value of the rule's law test: the largest one-sided p over its sub-rule comparisons (exact tails;
  // 1 when a comparison lacks support or R's mean is not above the rest's). For reports, not used to learn.
  double p_value(std::size_t index) const {
    if (index >= size_) return 1.0;
    const Entry& e = table_[index];
    const std::uint8_t count = e.removable();
    double worst = 0.0;
    for (std::uint8_t i = 0; i < (count == 0 ? std::uint8_t{1} : count); ++i) {
      const Stats rest = minus(count == 0 ? global_ : e.sub[i], e.own);
      const double p = law_.p_value(e.own, rest);
      if (p > worst) worst = p;
    }
    return worst;
  }

  std::size_t window_size() const { return window_.size(); }
  std::size_t window_capacity() const { return window_.capacity(); }
  // The i-th sample of the window, oldest first (a default Sample, and false, for i >= window_size()).
  Sample<Cap> window_sample(std::size_t i) const {
    if (i >= window_.size()) return Sample<Cap>{};
    return Window<Cap>::to_sample(window_.at(window_.oldest_seq() + static_cast<std::uint32_t>(i)));
  }
  bool window_high(std::size_t i) const {
    return i < window_.size() && window_.high(window_.oldest_seq() + static_cast<std::uint32_t>(i));
  }
  const Stats& window_stats() const { return global_; }
  const Counters& counters() const { return counters_; }
  const LearnerParams& params() const { return params_; }
  const LawTest& law_test() const { return law_; }
  float reward_scale() const { return reward_scale_; }
  std::uint8_t own_neuron() const { return own_; }
  std::uint8_t neurons() const { return neurons_; }
  std::uint8_t outputs(std::uint8_t neuron) const { return neuron < neurons_ ? shape_[neuron].outputs : 0; }
  std::uint8_t levels(std::uint8_t neuron, std::size_t input) const {
    return neuron < neurons_ && input < Cap::kInputs ? shape_[neuron].levels[input] : 0;
  }
  // A full generator cycle ended without any change to the table (reset by the next change).
  bool converged() const { return converged_; }
  // Candidates waiting in (or being scanned for) the batch.
  std::size_t batch_pending() const { return batch_size_ - finalize_index_; }

  // The largest single step learn_slice() can take, in units (its overshoot of the budget is below this).
  std::uint32_t max_step_units() const {
    const auto rules = static_cast<std::uint32_t>(Cap::kRules);
    const auto batch = static_cast<std::uint32_t>(Cap::kBatch);
    const std::uint32_t lookup = kUnitsPerLookup + 3u * rules / 2u + 2u * batch;
    const std::uint32_t test = law_.max_comparison_units() * static_cast<std::uint32_t>(Cap::kSubRules > 0 ? Cap::kSubRules : 1);
    const std::uint32_t finalize_step = test + kUnitsPerVictimCheck * rules;  // test, then a full table's victim search
    const std::uint32_t generator = kUnitsPerGeneratorStep + test + (module() ? 0u : neurons_);
    const std::uint32_t scan_step =
        kUnitsPerScannedSample + batch * (kUnitsPredicateCheck + kUnitsPerStatsUpdate * static_cast<std::uint32_t>(Cap::kPremise));
    std::uint32_t worst = finalize_step > generator ? finalize_step : generator;
    worst = worst > lookup + kUnitsPerGeneratorStep ? worst : lookup + kUnitsPerGeneratorStep;
    return worst > scan_step ? worst : scan_step;
  }

 private:
  enum class Phase : std::uint8_t { kGenerating, kScanning, kFinalizing };
  enum class Step : std::uint8_t { kBusy, kCandidate, kWrapped };

  using Shape = NeuronShape<Cap>;  // levels 0 = the neuron lacks this input

  bool module() const { return own_ != kAllNeurons; }

  SampleStatus check_sample(const Sample<Cap>& s) const {
    if (s.neuron >= neurons_) return SampleStatus::kBadNeuron;
    const Shape& shape = shape_[s.neuron];
    if (s.output >= shape.outputs) return SampleStatus::kBadOutput;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      if (s.levels[k] != kAbsent && s.levels[k] >= shape.levels[k]) return SampleStatus::kBadLevel;
    }
    return SampleStatus::kOk;
  }

  // Fisher binarisation: strictly above the current window mean (exact integer comparison), or the fixed one.
  bool binarise(std::int16_t r) const {
    if (params_.fixed_threshold) return r > params_.threshold;
    if (global_.n == 0) return false;
    return static_cast<std::int64_t>(r) * global_.n > global_.sum;
  }

  bool batch_live() const { return phase_ != Phase::kGenerating; }

  // The "high" flag is the given one, or binarise() against the window as it is after the eviction.
  SampleStatus insert(const Sample<Cap>& s, bool given, bool given_high) {
    const SampleStatus check = check_sample(s);
    if (check != SampleStatus::kOk) {
      ++counters_.samples_rejected;
      return check;
    }
    if (window_.full()) evict_oldest();
    const bool is_high = given ? given_high : binarise(s.reward);
    const Slot slot = Window<Cap>::to_slot(s);
    window_.push(slot, is_high);
    global_.add(slot.reward, is_high);
    std::uint32_t units = kUnitsPerSampleBookkeeping;
    units += apply_all<+1>(table_.data(), size_, slot, is_high);
    if (batch_live()) {
      // every sample entering after a scan started is past scan_end_: count it now
      units += apply_all<+1>(batch_.data() + finalize_index_, batch_size_ - finalize_index_, slot, is_high);
    }
    counters_.sample_units += units;
    note_sample_work(units);
    ++counters_.samples_added;
    return SampleStatus::kOk;
  }

  // Saturating: samples added while no slice runs (learning off) must not wrap the sum.
  void note_sample_work(std::uint32_t units) {
    pending_sample_units_ = pending_sample_units_ > 0xFFFFFFFFu - units ? 0xFFFFFFFFu : pending_sample_units_ + units;
  }

  // This slice's budget: slice_budget less the sample work since the last slice, at least a quarter of it.
  std::uint32_t slice_budget_now() const {
    const std::uint32_t full = params_.slice_budget;
    if (!params_.sample_work_in_budget) return full;
    const std::uint32_t floor = full / 4u > 0u ? full / 4u : 1u;
    return pending_sample_units_ >= full - floor ? floor : full - pending_sample_units_;
  }

  // Applies a sample to `count` entries. Y is tested here, before the call, because it rejects most rules.
  template <int Sign>
  static std::uint32_t apply_all(Entry* entries, std::size_t count, const Slot& slot, bool is_high) {
    std::uint32_t units = 0;
    const std::uint8_t output = slot.output;
    for (Entry* e = entries; e != entries + count; ++e) {
      units += e->output != output ? kUnitsRejectedByY : e->template apply<Sign>(slot, is_high);
    }
    return units;
  }

  void evict_oldest() {
    const std::uint32_t seq = window_.oldest_seq();
    const std::uint32_t position = window_.position(seq);
    const Slot& slot = window_.slot_at(position);
    const bool is_high = window_.high_at(position);
    global_.remove(slot.reward, is_high);
    std::uint32_t units = 0;
    units += apply_all<-1>(table_.data(), size_, slot, is_high);
    if (batch_live()) {
      const bool counted = static_cast<std::int32_t>(seq - scan_next_) < 0 ||
                           static_cast<std::int32_t>(seq - scan_end_) >= 0;
      if (counted) {
        units += apply_all<-1>(batch_.data() + finalize_index_, batch_size_ - finalize_index_, slot, is_high);
      } else {
        scan_next_ = seq + 1u;  // the scan had not reached it: it simply never counts
      }
    }
    window_.pop();
    counters_.sample_units += units;
    note_sample_work(units);
    ++counters_.samples_evicted;
  }

  // Can rule e apply to neuron j at all (so a learner for j must keep it)?
  bool can_apply(const Entry& e, std::uint8_t j) const {
    const Shape& shape = shape_[j];
    if (e.output >= shape.outputs) return false;
    if (e.key[0] != kNone && e.key[0] != j) return false;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      const std::uint8_t v = e.key[1 + k];
      if (v != kNone && v >= shape.levels[k]) return false;
    }
    return true;
  }
  bool applicable_somewhere(const Entry& e) const {
    if (module()) return can_apply(e, own_);
    for (std::uint8_t j = 0; j < neurons_; ++j) {
      if (can_apply(e, j)) return true;
    }
    return false;
  }

  // Does rule e apply to neuron j seeing `levels` (P, every X, and Y in j's alphabet)?
  static bool applies(const Entry& e, std::uint8_t j, const Levels<Cap>& levels, std::uint8_t outputs) {
    if (e.output >= outputs) return false;
    if (e.key[0] != kNone && e.key[0] != j) return false;
    for (std::size_t k = 0; k < Cap::kInputs; ++k) {
      const std::uint8_t v = e.key[1 + k];
      if (v != kNone && levels[k] != v) return false;
    }
    return true;
  }

  // May rule e decide at all? kBestLaw: a law with samples; kOptimistic: a law or a base rule. Both: long enough,
  // with enough input predicates.
  bool may_decide(const Entry& e, bool optimistic) const {
    const bool candidate = e.law() ? (optimistic || e.own.n > 0) : (optimistic && e.base());
    return candidate && e.length() >= params_.min_decision_length && e.inputs() >= params_.min_decision_inputs;
  }

  // Decision order: higher estimate, then larger support, then lower output, then smaller premise bytes.
  static bool better(const Entry& a, const Entry& b) {
    const int c = compare_means(a.own, b.own);
    if (c != 0) return c > 0;
    if (a.own.n != b.own.n) return a.own.n > b.own.n;
    if (a.output != b.output) return a.output < b.output;
    return a.key < b.key;
  }

  // An upper bound on the rules of length < d0 (besides the roots) the table must hold.
  std::size_t base_rule_bound() const {
    // e[i]: premises with i predicates over the attributes (elementary symmetric sums of their value counts).
    std::array<std::uint64_t, Cap::kPremise + 1> e{};
    e[0] = 1;
    auto include = [&e](std::uint64_t values) {
      for (std::size_t i = Cap::kPremise; i > 0; --i) {
        e[i] += e[i - 1] * values;
        if (e[i] > Cap::kRules * 4ull) e[i] = Cap::kRules * 4ull;  // saturate: only "too many" matters
      }
    };
    include(module() ? 1u : neurons_);
    for (std::size_t k = 0; k < Cap::kInputs; ++k) include(max_levels_[k]);
    std::uint64_t per_output = 0;
    const std::size_t removable = params_.d0 >= 2 ? params_.d0 - 2u : 0u;  // length < d0 -> predicates <= d0-2
    for (std::size_t i = 0; i <= removable && i <= Cap::kPremise; ++i) per_output += e[i];
    const std::uint64_t total = per_output * max_outputs_;
    return total > Cap::kRules * 4ull ? Cap::kRules * 4u : static_cast<std::size_t>(total);
  }

  std::uint16_t find_entry(const Entry& c) const {
    for (std::uint16_t i = 0; i < size_; ++i) {
      if (table_[i].same_premise(c)) return i;
    }
    return kNoRule;
  }

  // Runs the law test on a rule's current statistics.
  bool is_law(const Entry& e, std::uint32_t& units) const {
    const std::uint8_t count = e.removable();
    if (count == 0) return law_.beats(e.own, minus(global_, e.own), units);
    for (std::uint8_t i = 0; i < count; ++i) {
      if (!law_.beats(e.own, minus(e.sub[i], e.own), units)) return false;
    }
    return true;
  }

  bool refinable(const Entry& e) const {
    const std::uint8_t length = e.length();
    return length < params_.d_max && (length < params_.d0 || e.law());
  }

  std::uint8_t value_limit(const Entry& p, std::uint8_t attr) const {
    if (attr == 0) return module() ? 1 : neurons_;
    const std::size_t k = attr - 1u;
    std::uint8_t neuron = p.key[0];
    if (neuron == kNone && module()) neuron = own_;
    return neuron != kNone ? shape_[neuron].levels[k] : max_levels_[k];
  }

  // Re-tests the rule at `slot`; returns false when it was removed (a non-base rule that is no longer a law).
  bool revalidate(std::uint16_t slot, std::uint32_t& units) {
    Entry& e = table_[slot];
    ++counters_.revalidations;
    const bool law = is_law(e, units);
    if (law == e.law()) return true;
    if (!e.base() && !law) {
      remove(slot);
      ++counters_.laws_dropped;
      ++changes_;
      return false;
    }
    e.flags = static_cast<std::uint8_t>(law ? (e.flags | Entry::kLaw) : (e.flags & ~Entry::kLaw));
    ++counters_.base_status_changes;
    ++changes_;
    return true;
  }

  void remove(std::uint16_t slot) {
    --size_;
    if (slot != size_) table_[slot] = table_[size_];
  }

  Step generator_step(Entry& candidate, std::uint32_t& units) {
    units += kUnitsPerGeneratorStep;
    ++counters_.generator_steps;
    if (gen_slot_ >= size_) {
      gen_slot_ = 0;
      gen_visited_ = false;
      return Step::kWrapped;
    }
    const Entry& p = table_[gen_slot_];
    if (!gen_visited_ || !(p.key == gen_key_ && p.output == gen_output_)) {
      gen_key_ = p.key;
      gen_output_ = p.output;
      gen_attr_ = 0;
      gen_value_ = 0;
      gen_visited_ = true;
      if (!revalidate(gen_slot_, units)) {
        gen_visited_ = false;  // another rule moved into this slot: visit it next
        return Step::kBusy;
      }
      if (!refinable(table_[gen_slot_])) advance_generator();
      return Step::kBusy;
    }
    while (gen_attr_ < Cap::kAttributes) {
      if (p.key[gen_attr_] != kNone) {
        ++gen_attr_;
        gen_value_ = 0;
        continue;
      }
      const std::uint8_t limit = value_limit(p, gen_attr_);
      if (gen_value_ >= limit) {
        ++gen_attr_;
        gen_value_ = 0;
        continue;
      }
      const std::uint8_t value = (gen_attr_ == 0 && module()) ? own_ : gen_value_;
      ++gen_value_;
      candidate = Entry{};
      candidate.key = p.key;
      candidate.key[gen_attr_] = value;
      candidate.output = p.output;
      if (!module()) units += neurons_;
      if (!applicable_somewhere(candidate)) return Step::kBusy;
      return Step::kCandidate;
    }
    advance_generator();
    return Step::kBusy;
  }

  void advance_generator() {
    ++gen_slot_;
    gen_visited_ = false;
  }

  void queue(const Entry& candidate, std::uint32_t& units) {
    units += kUnitsPerLookup + 3u * size_ / 2u + 2u * batch_size_;
    bool duplicate = find_entry(candidate) != kNoRule;
    for (std::uint8_t b = 0; b < batch_size_ && !duplicate; ++b) duplicate = batch_[b].same_premise(candidate);
    if (duplicate) {
      ++counters_.candidates_duplicate;
      return;
    }
    batch_[batch_size_++] = candidate;
    ++counters_.candidates_generated;
    if (batch_size_ == Cap::kBatch) start_scan();
  }

  void start_scan() {
    phase_ = Phase::kScanning;
    finalize_index_ = 0;
    scan_next_ = window_.oldest_seq();
    scan_end_ = window_.end_seq();
  }

  void scan(std::uint32_t& units, std::uint32_t budget) {
    while (units < budget && scan_next_ != scan_end_) {
      const std::uint32_t position = window_.position(scan_next_);
      const Slot& slot = window_.slot_at(position);
      const bool is_high = window_.high_at(position);
      units += kUnitsPerScannedSample + apply_all<+1>(batch_.data(), batch_size_, slot, is_high);
      ++scan_next_;
      ++counters_.scanned_samples;
    }
    if (scan_next_ == scan_end_) phase_ = Phase::kFinalizing;
  }

  void finalize(Entry& c, std::uint32_t& units) {
    ++counters_.candidates_evaluated;
    const bool law = is_law(c, units);
    const bool base = c.length() < params_.d0;
    if (!law && !base) return;
    c.flags = static_cast<std::uint8_t>((law ? Entry::kLaw : 0u) | (base ? Entry::kBase : 0u));
    if (store(c, units)) {
      ++changes_;
      if (law) ++counters_.laws_accepted;
    }
  }

  // Table-full policy: the incoming rule replaces the stored non-base rule with the lowest estimate (ties: smaller
  // support, then the later slot) when it is a base rule or its estimate is higher; otherwise it is dropped.
  bool store(const Entry& c, std::uint32_t& units) {
    if (size_ < Cap::kRules) {
      table_[size_++] = c;
      return true;
    }
    units += kUnitsPerVictimCheck * size_;
    std::uint16_t victim = kNoRule;
    for (std::uint16_t i = 0; i < size_; ++i) {
      const Entry& e = table_[i];
      if (e.base()) continue;
      if (victim == kNoRule || weaker_or_equal(e, table_[victim])) victim = i;
    }
    if (victim == kNoRule || (!c.base() && !weaker(table_[victim], c))) {
      ++counters_.table_full_rejections;
      return false;
    }
    table_[victim] = c;
    ++counters_.table_full_evictions;
    return true;
  }
  // Estimate order for eviction; an empty rule ranks lowest.
  static int compare_estimates(const Entry& a, const Entry& b) {
    if (a.own.n == 0 || b.own.n == 0) return (a.own.n == 0 ? 0 : 1) - (b.own.n == 0 ? 0 : 1);
    const int c = compare_means(a.own, b.own);
    if (c != 0) return c;
    return a.own.n < b.own.n ? -1 : (a.own.n > b.own.n ? 1 : 0);
  }
  static bool weaker(const Entry& a, const Entry& b) { return compare_estimates(a, b) < 0; }
  static bool weaker_or_equal(const Entry& a, const Entry& b) { return compare_estimates(a, b) <= 0; }

  void close_cycle(std::uint32_t& units) {
    units += kUnitsPerPhaseStep;
    ++counters_.generator_cycles;
    converged_ = changes_ == 0;
    changes_ = 0;
    cycle_end_pending_ = false;
  }

  // Configuration.
  bool configured_ = false;
  LearnerParams params_{};
  LawTest law_{};
  std::uint8_t own_ = kAllNeurons;
  std::uint8_t neurons_ = 0;
  std::uint8_t max_outputs_ = 0;
  std::array<std::uint8_t, Cap::kInputs> max_levels_{};
  std::array<Shape, Cap::kNeurons> shape_{};
  float reward_scale_ = 1.0f;
  std::uint32_t exploration_threshold_ = 0;

  // Experience.
  Window<Cap> window_{};
  Stats global_{};

  // Rules, compact in [0, size_).
  std::array<Entry, Cap::kRules> table_{};
  std::uint16_t size_ = 0;

  // The batch and its backfill scan over [scan_next_, scan_end_).
  std::array<Entry, Cap::kBatch> batch_{};
  std::uint8_t batch_size_ = 0;
  std::uint8_t finalize_index_ = 0;
  Phase phase_ = Phase::kGenerating;
  std::uint32_t scan_next_ = 0;
  std::uint32_t scan_end_ = 0;

  // The generator's position: the rule at gen_slot_ (identified by its premise) and its next refinement.
  std::uint16_t gen_slot_ = 0;
  bool gen_visited_ = false;
  std::uint8_t gen_attr_ = 0;
  std::uint8_t gen_value_ = 0;
  std::array<std::uint8_t, Cap::kAttributes> gen_key_{};
  std::uint8_t gen_output_ = 0;
  bool cycle_end_pending_ = false;
  std::uint32_t changes_ = 0;
  bool converged_ = false;
  std::uint32_t pending_sample_units_ = 0;  // add_sample() work since the last slice

  Counters counters_{};
};

}  // namespace vertebra::core
