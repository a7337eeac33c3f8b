// The SPI rule learner: an experience window, a table of rules with exact incremental statistics, and an
// amortised semantic-probabilistic-inference search that runs in bounded slices. This class is the facade;
// each job has its own header:
//   learner_scope.hpp    which neurons, inputs and outputs the rules may name (configure());
//   window.hpp           the ring of samples; the bookkeeping that keeps every statistic exact is here (insert());
//   rule_table.hpp       the rules and the table-full policy;
//   search.hpp           the generator, the batch and its backfill scan (learn_slice());
//   decision_policy.hpp  the choice of a rule for a decision (decide()).
//
// Use, once per control cycle: add_sample() for each sample of the previous cycle, learn_slice() once, then
// decide(). Statistics always come from the pooled window: common rules from every neuron's samples, specific
// ones from j's own.
//
// Work units (work_units.hpp, docs/learner.md) are about 10 Cortex-M4 instructions each, whatever the step.
// learn_slice() stops as soon as it has spent its budget, so it spends at most budget - 1 + max_step_units().
// Its budget is slice_budget minus the units add_sample() spent since the previous slice (with
// LearnerParams::sample_work_in_budget, the default), but never less than a quarter of slice_budget: so a
// control cycle (its samples and its slice) costs about slice_budget units however big the table grows, until
// the samples alone need more than three quarters of it.
#pragma once

#include <cstddef>
#include <cstdint>

#include "firmware/core/config.hpp"
#include "firmware/core/counters.hpp"
#include "firmware/core/decision.hpp"
#include "firmware/core/decision_policy.hpp"
#include "firmware/core/law_test.hpp"
#include "firmware/core/learner_scope.hpp"
#include "firmware/core/premise.hpp"
#include "firmware/core/rng.hpp"
#include "firmware/core/rule.hpp"
#include "firmware/core/rule_table.hpp"
#include "firmware/core/sample.hpp"
#include "firmware/core/search.hpp"
#include "firmware/core/stats.hpp"
#include "firmware/core/window.hpp"

namespace vertebra::core {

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
  [[nodiscard]] ConfigStatus configure(const NetworkConfig<Cap>& net, const LearnerParams& params,
                                       std::uint8_t own_neuron) {
    configured_ = false;
    const ConfigStatus status = net.validate();
    if (!status.ok()) return status;
    return configure(net.shape(), params, own_neuron);
  }

  // The same from the network's shape alone (its quantizers validated by whoever holds them).
  [[nodiscard]] ConfigStatus configure(const NetworkShape<Cap>& net, const LearnerParams& params,
                                       std::uint8_t own_neuron) {
    configured_ = false;
    ConfigStatus status = net.validate();
    if (!status.ok()) return status;
    status = validate<Cap>(params);
    if (!status.ok()) return status;
    if (own_neuron != kAllNeurons && own_neuron >= net.neurons) return {ConfigError::kBadNeuron, own_neuron};
    status = law_.configure(params.test, params.alpha, params.min_support);
    if (!status.ok()) return status;

    params_ = params;
    scope_.set(net, own_neuron);
    if (scope_.base_rule_bound(params_.d0) > Cap::kRules) return {ConfigError::kTableTooSmall};

    exploration_threshold_ = Rng::probability_threshold(params.exploration);
    window_.reset(params.window == 0 ? static_cast<std::uint32_t>(Cap::kWindow) : params.window);
    global_ = Stats{};
    counters_ = Counters{};
    table_.clear();
    search_.restart(0);
    pending_sample_units_ = 0;
    samples_since_marks_cleared_ = 0;
    // The roots, "(y=first_root)" first (LearnerParams::first_root), then the others in output order.
    const std::uint8_t outputs = scope_.max_outputs();
    const std::uint8_t first = params_.first_root < outputs ? params_.first_root : std::uint8_t{0};
    append_root(first);
    for (std::uint8_t c = 0; c < outputs; ++c) {
      if (c != first) append_root(c);
    }
    configured_ = true;
    return {};
  }

  bool configured() const { return configured_; }

  // Makes this module's learner keep the rules of neuron `neuron` instead of its own (a module that takes over
  // another's role, the head's: docs/robustness.md). The window and its samples stay; rules that cannot apply to
  // `neuron` are removed, the roots are kept, and the search starts its round again, so the rules of the role it
  // now plays are found from the window as it is. False (nothing changed) when the learner is not a module's, not
  // configured, or `neuron` is outside the network, has another alphabet size, or would need more base rules
  // than the table holds.
  [[nodiscard]] bool set_own_neuron(std::uint8_t neuron) {
    if (!configured_ || !scope_.module() || neuron >= scope_.neurons()) return false;
    if (neuron == scope_.own()) return true;
    const std::uint8_t before = scope_.own();
    // The roots (y=0) .. stay, with their statistics: the same alphabet is needed.
    if (scope_.shape(neuron).outputs != scope_.shape(before).outputs) return false;
    scope_.set_own(neuron);
    if (scope_.base_rule_bound(params_.d0) > Cap::kRules) {
      scope_.set_own(before);
      return false;
    }
    for (std::uint16_t i = 0; i < table_.size();) {
      if (!scope_.keeps(table_[i])) {
        table_.remove(i);
        continue;
      }
      ++i;
    }
    search_.restart(1);
    return true;
  }

  // Changes the parameters of a running learner (a service write) without forgetting the window or the rules:
  // the law test, exploration and search depths apply from the next slice; the window size cannot change
  // (params.window must equal the current one, or 0 for the capacity). Invalid parameters change nothing.
  // The batch in progress is abandoned (its candidates come round again), rules longer than the changed d_max are
  // removed, and the base flags follow the changed d0. Cost: one pass over the table, plus LawTest::configure().
  [[nodiscard]] ConfigStatus set_params(const LearnerParams& params) {
    if (!configured_) return {ConfigError::kNotConfigured};
    ConfigStatus status = validate<Cap>(params);
    if (!status.ok()) return status;
    const std::uint32_t window = params.window == 0 ? static_cast<std::uint32_t>(Cap::kWindow) : params.window;
    if (window != window_.capacity()) return {ConfigError::kBadWindow};
    if (scope_.base_rule_bound(params.d0) > Cap::kRules) return {ConfigError::kTableTooSmall};
    LawTest law = law_;
    status = law.configure(params.test, params.alpha, params.min_support);
    if (!status.ok()) return status;
    params_ = params;
    law_ = law;
    exploration_threshold_ = Rng::probability_threshold(params.exploration);
    for (std::uint16_t i = 0; i < table_.size();) {
      Entry& e = table_[i];
      const std::uint8_t length = e.length();
      if (exceeds_depth(length, params_.d_max)) {
        table_.remove(i);
        continue;
      }
      const bool base = is_base_rule(length, params_.d0);
      e.flags = static_cast<std::uint8_t>(base ? (e.flags | Entry::kBase) : (e.flags & ~Entry::kBase));
      ++i;
    }
    search_.restart(1);
    return {};
  }

  // Adds one sample (evicting the oldest when the window is full) and updates every statistic it belongs to.
  // Cost: kUnitsPerSampleBookkeeping plus one pass over the table and the batch for the eviction and one for the
  // insertion (work_units.hpp), counted in Counters::sample_units and taken out of the next slice's budget.
  // Not [[nodiscard]], unlike the other status results: a refused sample is also counted
  // (Counters::samples_rejected), so a caller that feeds a stream may read the count instead.
  SampleStatus add_sample(const Sample<Cap>& s) {
    if (!configured_) return SampleStatus::kNotConfigured;
    return insert(s, false, false);
  }

  // add_sample() for a sample of a saved window (restore_rule()), with the Fisher "high" flag it had then
  // (window_high()): against the mean of the samples replayed before it, it could come out otherwise.
  [[nodiscard]] SampleStatus restore_sample(const Sample<Cap>& s, bool is_high) {
    if (!configured_) return SampleStatus::kNotConfigured;
    return insert(s, true, is_high);
  }

  // One bounded piece of the search. Returns the units spent (< slice_budget + max_step_units(); see the top).
  std::uint32_t learn_slice() {
    if (!configured_) return 0;
    const std::uint32_t budget = slice_budget_now();
    pending_sample_units_ = 0;
    const std::uint32_t units = search_.run({table_, counters_, scope_, params_, law_, window_, global_}, budget);
    ++counters_.slices;
    counters_.units += units;
    return units;
  }

  // The output for neuron `neuron` seeing `levels` (decision_policy.hpp); an invalid Decision when the learner is
  // not configured or the neuron is outside the network.
  Decision<Cap> decide(std::uint8_t neuron, const Levels<Cap>& levels, Rng& rng) {
    if (!configured_ || neuron >= scope_.neurons()) return Decision<Cap>{};
    return decide_by_rules(table_, params_, exploration_threshold_, neuron, scope_.shape(neuron).outputs, levels,
                           rng, counters_);
  }

  // Restores one rule of a saved learner (firmware/app/learner_image.hpp): the rule joins the table with its law
  // flag, as if the search had found it. Only while the window is empty, i.e. right after configure(): the saved
  // samples, added afterwards with restore_sample(), then give every rule exact statistics, and the generator re-tests
  // the rules on them as it walks the table. The learner must be configured as the saved one was.
  [[nodiscard]] RestoreStatus restore_rule(const Premise<Cap>& premise, bool law) {
    if (!configured_) return RestoreStatus::kNotConfigured;
    if (window_.size() != 0) return RestoreStatus::kWindowNotEmpty;
    const Entry e = Entry::from_premise(premise);
    if (premise.neuron != kNone && premise.neuron >= scope_.neurons()) return RestoreStatus::kNotApplicable;
    if (!scope_.keeps(e)) return RestoreStatus::kNotApplicable;
    const std::uint8_t length = e.length();
    if (exceeds_depth(length, params_.d_max)) return RestoreStatus::kTooLong;
    const bool base = is_base_rule(length, params_.d0);
    if (!base && !law) return RestoreStatus::kNotALaw;
    const std::uint16_t existing = table_.find(e);
    Entry* target = nullptr;
    if (existing != kNoRule) {
      if (!table_[existing].base() || length != 1) return RestoreStatus::kDuplicate;
      target = &table_[existing];
    } else {
      if (table_.full()) return RestoreStatus::kTableFull;
      target = &table_.append(e);
    }
    target->flags = static_cast<std::uint8_t>((law ? Entry::kLaw : 0u) | (base ? Entry::kBase : 0u));
    search_.note_change();
    return RestoreStatus::kOk;
  }

  // --- Inspection -------------------------------------------------------------------------------------------
  std::size_t rule_count() const { return table_.size(); }
  RuleInfo<Cap> rule(std::size_t index) const {
    RuleInfo<Cap> info;
    if (index >= table_.size()) return info;
    const Entry& e = table_[index];
    info.premise = e.premise();
    info.stats = e.own;
    info.law = e.law();
    info.base = e.base();
    info.length = e.length();
    return info;
  }
  // The stored form of a rule, with its sub-rule statistics (for tests and diagnostics).
  const Entry& entry(std::size_t index) const { return table_[index < table_.size() ? index : 0]; }
  // Table index of the rule with this premise, or kNoRule.
  std::uint16_t find(const Premise<Cap>& p) const { return table_.find(Entry::from_premise(p)); }
  // The p-value of the rule's law test: the largest one-sided p over its sub-rule comparisons (exact tails;
  // 1 when a comparison lacks support or R's mean is not above the rest's). For reports, not used to learn.
  double p_value(std::size_t index) const {
    if (index >= table_.size()) return 1.0;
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
  float reward_scale() const { return scope_.reward_scale(); }
  std::uint8_t own_neuron() const { return scope_.own(); }
  std::uint8_t neurons() const { return scope_.neurons(); }
  std::uint8_t outputs(std::uint8_t neuron) const { return neuron < scope_.neurons() ? scope_.shape(neuron).outputs : 0; }
  std::uint8_t levels(std::uint8_t neuron, std::size_t input) const {
    return neuron < scope_.neurons() && input < Cap::kInputs ? scope_.shape(neuron).levels[input] : 0;
  }
  // A full generator cycle ended without any change to the table (reset by the next change).
  bool converged() const { return search_.converged(); }
  // Candidates waiting in (or being scanned for) the batch.
  std::size_t batch_pending() const { return search_.batch_pending(); }
  // The largest single step learn_slice() can take, in units (its overshoot of the budget is below this).
  std::uint32_t max_step_units() const { return Search<Cap>::max_step_units(law_, scope_); }

 private:
  // Appends the root "(y=output)" if a kept neuron's alphabet has that output (LearnerScope::keeps).
  void append_root(std::uint8_t output) {
    Entry root;
    root.output = output;
    root.flags = Entry::kBase;
    if (scope_.keeps(root)) table_.append(root);
  }

  // --- Window bookkeeping: every statistic stays an exact sum over the window --------------------------------

  // Fisher binarisation: strictly above the current window mean (exact integer comparison), or the fixed one.
  bool binarise(std::int16_t r) const {
    if (params_.fixed_threshold) return r > params_.threshold;
    if (global_.n == 0) return false;
    return static_cast<std::int64_t>(r) * global_.n > global_.sum;
  }

  // The "high" flag is the given one, or binarise() against the window as it is after the eviction.
  SampleStatus insert(const Sample<Cap>& s, bool given, bool given_high) {
    const SampleStatus check = scope_.check_sample(s);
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
    const bool mark = params_.retrial_samples != 0;
    units += apply_to_all<+1>(table_.data(), table_.size(), slot, is_high, mark);
    if (mark && ++samples_since_marks_cleared_ >= params_.retrial_samples) units += clear_tried_marks();
    units += search_.sample_entered(slot, is_high);
    counters_.sample_units += units;
    note_sample_work(units);
    ++counters_.samples_added;
    return SampleStatus::kOk;
  }

  // Every rule may be re-tried again once its samples have left the window (LearnerParams::retrial_samples).
  std::uint32_t clear_tried_marks() {
    samples_since_marks_cleared_ = 0;
    for (std::uint16_t i = 0; i < table_.size(); ++i) {
      table_[i].flags = static_cast<std::uint8_t>(table_[i].flags & ~Entry::kTried);
    }
    return kUnitsPerMarkCleared * static_cast<std::uint32_t>(table_.size());
  }

  void evict_oldest() {
    const std::uint32_t seq = window_.oldest_seq();
    const std::uint32_t position = window_.position(seq);
    const Slot& slot = window_.slot_at(position);
    const bool is_high = window_.high_at(position);
    global_.remove(slot.reward, is_high);
    std::uint32_t units = 0;
    units += apply_to_all<-1>(table_.data(), table_.size(), slot, is_high);
    units += search_.sample_leaving(seq, slot, is_high);
    window_.pop();
    counters_.sample_units += units;
    note_sample_work(units);
    ++counters_.samples_evicted;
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

  bool configured_ = false;
  LearnerParams params_{};
  LawTest law_{};
  LearnerScope<Cap> scope_{};
  std::uint32_t exploration_threshold_ = 0;
  Window<Cap> window_{};
  Stats global_{};
  RuleTable<Cap> table_{};
  Search<Cap> search_{};
  std::uint32_t pending_sample_units_ = 0;  // add_sample() work since the last slice
  std::uint32_t samples_since_marks_cleared_ = 0;  // LearnerParams::retrial_samples
  Counters counters_{};
};

}  // namespace vertebra::core
