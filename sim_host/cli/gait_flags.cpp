#include "sim_host/cli/gait_flags.hpp"

#include <algorithm>

#include <cstdio>
#include <set>

#include "sim_host/cli/app.hpp"

namespace vertebra::sim::cli {
namespace {

std::string flag_name(std::string_view name) {
  std::string flag = "--";
  for (char c : name) flag += c == '_' ? '-' : c;
  return flag;
}

std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", v);
  return text;
}

GaitKind chosen_kind(const GaitFlags& flags, RobotKind robot) {
  const GaitKind natural = gait_for(robot);
  if (flags.gait_option->count() == 0) return natural;
  auto kind = parse_gait_kind(flags.gait);
  if (!kind) throw CommandError("--gait: " + kind.error().message);
  if (*kind != natural) {
    throw CommandError("--gait " + flags.gait + " does not drive a " + std::string(to_string(robot)) + " (use --gait " +
                       std::string(to_string(natural)) + ")");
  }
  return *kind;
}

// Rejects flags of the other gait and values outside a parameter's range.
void check_flags(const GaitFlags& flags, GaitKind kind) {
  const auto params = gait_parameters(kind);
  for (const auto& [name, option] : flags.options) {
    if (option->count() == 0) continue;
    const GaitParameterInfo* info = nullptr;
    for (const GaitParameterInfo& p : params) {
      if (p.name == name) info = &p;
    }
    if (info == nullptr) {
      throw CommandError(flag_name(name) + " is not a parameter of the " + std::string(to_string(kind)) + " gait");
    }
    for (double v : flags.values.at(name)) {
      if (!(v >= info->min && v <= info->max)) {
        throw CommandError(flag_name(name) + ": " + number(v) + " is out of range [" + number(info->min) + ", " +
                           number(info->max) + "]");
      }
    }
  }
}

}  // namespace

std::vector<int> limp_joints(const GaitFlags& flags, int joints) {
  std::vector<int> limp;
  for (int j : flags.limp) {
    if (j < 1 || j > joints) {
      throw CommandError("--limp " + std::to_string(j) + ": the robot's joints are 1.." + std::to_string(joints));
    }
    if (std::find(limp.begin(), limp.end(), j - 1) == limp.end()) limp.push_back(j - 1);
  }
  return limp;
}

void add_gait_flags(CLI::App& command, GaitFlags& flags, bool lists) {
  command.add_option("--limp", flags.limp,
                     "Hold joint J (a module id, 1-based) limp for the whole run, as a dead module's: what the gait "
                     "can still do around it (repeatable)")
      ->type_name("J")
      ->allow_extra_args(false);
  flags.gait_option = command.add_option("--gait", flags.gait, "serpenoid (snake) or metachronal (multiped); default: "
                                                               "the robot's gait")
                          ->check(CLI::IsMember({"serpenoid", "metachronal"}))
                          ->type_name("GAIT");
  // One flag per distinct parameter name; a name both gaits share (frequency, phase_lag) gets one flag.
  std::set<std::string> added;
  for (GaitKind kind : {GaitKind::kSerpenoid, GaitKind::kMetachronal}) {
    for (const GaitParameterInfo& p : gait_parameters(kind)) {
      const std::string name(p.name);
      std::string help;
      for (GaitKind other : {GaitKind::kSerpenoid, GaitKind::kMetachronal}) {
        for (const GaitParameterInfo& q : gait_parameters(other)) {
          if (q.name != p.name) continue;
          if (!help.empty()) help += "; ";
          help += std::string(to_string(other)) + ": " + std::string(q.help) + ", " + std::string(q.unit) +
                  (lists ? ", default grid " : ", default ");
          if (lists) {
            for (int i = 0; i < q.grid_size; ++i) {
              if (i > 0) help += ',';
              help += number(q.grid[static_cast<std::size_t>(i)]);
            }
          } else {
            help += number(q.default_value);
          }
        }
      }
      if (!added.insert(name).second) continue;
      std::vector<double>& values = flags.values[name];
      CLI::Option* option = command.add_option(flag_name(p.name), values, help);
      if (lists) {
        option->delimiter(',')->type_name("V,V,...")->expected(1, 64);
      } else {
        option->expected(1)->type_name("V");
      }
      flags.options[name] = option;
    }
  }
}

Gait make_gait(const GaitFlags& flags, RobotKind robot) {
  const GaitKind kind = chosen_kind(flags, robot);
  check_flags(flags, kind);
  Gait gait = Gait::defaults(kind);
  const auto params = gait_parameters(kind);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& values = flags.values.at(std::string(params[i].name));
    if (!values.empty()) gait.values[i] = values.back();
  }
  return gait;
}

SweepGrid make_grid(const GaitFlags& flags, RobotKind robot) {
  const GaitKind kind = chosen_kind(flags, robot);
  check_flags(flags, kind);
  SweepGrid grid = SweepGrid::defaults(kind);
  const auto params = gait_parameters(kind);
  for (std::size_t i = 0; i < params.size(); ++i) {
    const auto& values = flags.values.at(std::string(params[i].name));
    if (!values.empty()) grid.values[i] = values;
  }
  return grid;
}

std::string describe(const Gait& gait) {
  std::string text(to_string(gait.kind));
  const auto params = gait_parameters(gait.kind);
  for (std::size_t i = 0; i < params.size(); ++i) {
    text += ' ';
    text += params[i].name;
    text += '=';
    text += number(gait.values[i]);
  }
  return text;
}

}  // namespace vertebra::sim::cli
