// The baselines and their hyper-parameters; the defaults were tuned on seeds 1001-1005 (docs/comparison.md,
// "Hyper-parameters"). `vertebra baseline
// --set NAME=VALUE` changes one; every name belongs to one method, and a name of another method, an unknown
// name or a value out of range is an error that says so.
#pragma once

#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "sim_host/baselines/es.hpp"
#include "sim_host/baselines/qlearning.hpp"
#include "sim_host/baselines/spsa.hpp"
#include "sim_host/result.hpp"

namespace vertebra::sim::baselines {

enum class Method { kSpsa, kEs, kQ };

std::string_view to_string(Method method);
Result<Method> parse_method(std::string_view text);

struct SpsaSettings {
  SpsaGains gains;
  double trial_s = 2.0;       // each of the plus and minus trials, s
  double transient_s = 0.5;   // the start of a trial left out of its reward (the oscillators re-lock), s
  double coupling = 4.0;      // the oscillators' w, rad/s
  double min_frequency_hz = 0.25;
  double max_frequency_hz = 2.5;  // four control periods per cycle
  double max_amplitude = 1.2;     // rad
};

struct EsSettings {
  EsShape shape;
  double episode_s = 4.0;   // simulated seconds per evaluation, after its reset
  double warmup_s = 1.0;    // the start of an episode left out of its fitness, s
  double deploy_s = 60.0;   // the end of the budget, spent walking the best genome (the net-progress window)
};

struct BaselineSettings {
  Method method = Method::kSpsa;
  SpsaSettings spsa;
  EsSettings es;
  QParams q;
};

// "NAME=VALUE" for settings.method; an Error names the setting and what is wrong.
Result<void> apply_setting(BaselineSettings& settings, const std::string& assignment);

// Every setting of settings.method, NAME -> value (summary.json's "settings").
nlohmann::json settings_json(const BaselineSettings& settings);

// "NAME (default D, range) help" lines of every method, for --help.
std::string settings_help();

}  // namespace vertebra::sim::baselines
