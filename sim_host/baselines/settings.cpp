#include "sim_host/baselines/settings.hpp"

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

namespace vertebra::sim::baselines {
namespace {

// One tunable: where it lives in the settings, its range, and whether it is a whole number or a flag.
struct Setting {
  Method method;
  const char* name;
  double min;
  double max;
  enum Kind { kNumber, kWhole, kFlag } kind;
  const char* help;
  double (*get)(const BaselineSettings&);
  void (*set)(BaselineSettings&, double);
};

// A getter and a setter for a field, as captureless lambdas (the table is built once).
#define VERTEBRA_FIELD(expr)                                               \
  [](const BaselineSettings& s) { return static_cast<double>(s.expr); },   \
      [](BaselineSettings& s, double v) { s.expr = static_cast<decltype(s.expr)>(v); }

const std::vector<Setting>& table() {
  static const std::vector<Setting> t = {
      {Method::kSpsa, "gain", 0.0, 10.0, Setting::kNumber, "SPSA step gain a (normalised units per m/s over 2c)",
       VERTEBRA_FIELD(spsa.gains.gain)},
      {Method::kSpsa, "perturbation", 1e-4, 0.5, Setting::kNumber, "SPSA perturbation c (normalised units)",
       VERTEBRA_FIELD(spsa.gains.perturbation)},
      {Method::kSpsa, "trial_s", 0.2, 60.0, Setting::kNumber, "seconds of each plus and minus trial",
       VERTEBRA_FIELD(spsa.trial_s)},
      {Method::kSpsa, "transient_s", 0.0, 30.0, Setting::kNumber, "seconds at a trial's start not rewarded",
       VERTEBRA_FIELD(spsa.transient_s)},
      {Method::kSpsa, "coupling", 0.0, 20.0, Setting::kNumber, "oscillator coupling w, rad/s",
       VERTEBRA_FIELD(spsa.coupling)},
      {Method::kSpsa, "min_frequency_hz", 0.01, 5.0, Setting::kNumber, "lowest oscillator frequency",
       VERTEBRA_FIELD(spsa.min_frequency_hz)},
      {Method::kSpsa, "max_frequency_hz", 0.01, 5.0, Setting::kNumber, "highest oscillator frequency",
       VERTEBRA_FIELD(spsa.max_frequency_hz)},
      {Method::kSpsa, "max_amplitude", 0.0, 1.4, Setting::kNumber, "largest oscillator amplitude, rad",
       VERTEBRA_FIELD(spsa.max_amplitude)},
      {Method::kEs, "mu", 1, 100, Setting::kWhole, "parents",
       VERTEBRA_FIELD(es.shape.mu)},
      {Method::kEs, "lambda", 1, 100, Setting::kWhole, "offspring per generation",
       VERTEBRA_FIELD(es.shape.lambda)},
      {Method::kEs, "initial_step", 0.01, 0.5, Setting::kNumber, "initial mutation step (normalised units)",
       VERTEBRA_FIELD(es.shape.initial_step)},
      {Method::kEs, "episode_s", 0.5, 600.0, Setting::kNumber, "simulated seconds per evaluation",
       VERTEBRA_FIELD(es.episode_s)},
      {Method::kEs, "warmup_s", 0.0, 60.0, Setting::kNumber, "seconds at an episode's start left out of its fitness",
       VERTEBRA_FIELD(es.warmup_s)},
      {Method::kEs, "deploy_s", 0.0, 3600.0, Setting::kNumber, "seconds at the end spent walking the best genome",
       VERTEBRA_FIELD(es.deploy_s)},
      {Method::kQ, "alpha", 0.0, 1.0, Setting::kNumber, "Q-learning rate",
       VERTEBRA_FIELD(q.alpha)},
      {Method::kQ, "gamma", 0.0, 0.999, Setting::kNumber, "discount per control period",
       VERTEBRA_FIELD(q.gamma)},
      {Method::kQ, "epsilon", 0.0, 1.0, Setting::kNumber, "probability of a random action",
       VERTEBRA_FIELD(q.epsilon)},
      {Method::kQ, "first_of_ties", 0, 1, Setting::kFlag, "1: ties go to the first output; 0: to a random one",
       VERTEBRA_FIELD(q.first_of_ties)},
      {Method::kQ, "steps", 1, 50, Setting::kWhole, "n of the n-step return (periods of reward per update)",
       VERTEBRA_FIELD(q.steps)},
      {Method::kQ, "explore_s", 0.0, 1e6, Setting::kNumber, "seconds of exploration falling from 1 to epsilon",
       VERTEBRA_FIELD(q.explore_s)},
  };
  return t;
}
#undef VERTEBRA_FIELD

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

}  // namespace

std::string_view to_string(Method method) {
  switch (method) {
    case Method::kSpsa: return "spsa";
    case Method::kEs: return "es";
    case Method::kQ: return "q";
  }
  return "?";
}

Result<Method> parse_method(std::string_view text) {
  for (Method m : {Method::kSpsa, Method::kEs, Method::kQ}) {
    if (text == to_string(m)) return m;
  }
  return Error{"unknown method '" + std::string(text) + "' (spsa, es or q)"};
}

Result<void> apply_setting(BaselineSettings& settings, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0 || eq + 1 == assignment.size()) {
    return Error{"--set " + assignment + ": expected NAME=VALUE (e.g. gain=0.1)"};
  }
  const std::string name = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  const Setting* found = nullptr;
  for (const Setting& s : table()) {
    if (name != s.name) continue;
    if (s.method == settings.method) found = &s;
    else if (found == nullptr) {
      return Error{"--set " + assignment + ": '" + name + "' is a setting of --method " +
                   std::string(to_string(s.method)) + ", not of " + std::string(to_string(settings.method))};
    }
  }
  if (found == nullptr) {
    std::string names;
    for (const Setting& s : table()) {
      if (s.method == settings.method) names += (names.empty() ? "" : ", ") + std::string(s.name);
    }
    return Error{"--set " + assignment + ": unknown setting '" + name + "' (--method " +
                 std::string(to_string(settings.method)) + " has " + names + ")"};
  }
  errno = 0;
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || errno == ERANGE || !std::isfinite(v)) {
    return Error{"--set " + assignment + ": '" + text + "' is not a finite number"};
  }
  if (found->kind != Setting::kNumber && v != std::floor(v)) {
    return Error{"--set " + assignment + ": '" + name + "' takes a whole number"};
  }
  if (v < found->min || v > found->max) {
    return Error{"--set " + assignment + ": '" + name + "' must be in [" + number(found->min) + ", " +
                 number(found->max) + "]"};
  }
  found->set(settings, v);
  return {};
}

nlohmann::json settings_json(const BaselineSettings& settings) {
  nlohmann::json j = nlohmann::json::object();
  for (const Setting& s : table()) {
    if (s.method != settings.method) continue;
    const double v = s.get(settings);
    if (s.kind == Setting::kNumber) j[s.name] = v;
    else j[s.name] = static_cast<long long>(v);
  }
  return j;
}

std::string settings_help() {
  BaselineSettings defaults;
  std::string out;
  for (Method m : {Method::kSpsa, Method::kEs, Method::kQ}) {
    out += std::string(to_string(m)) + ":";
    for (const Setting& s : table()) {
      if (s.method != m) continue;
      out += " " + std::string(s.name) + "=" + number(s.get(defaults));
    }
    out += "\n";
  }
  return out;
}

}  // namespace vertebra::sim::baselines
