#include "sim_host/reference_speeds.hpp"

#include <filesystem>

#include "sim_host/toml_reader.hpp"

namespace vertebra::sim {

Result<ReferenceLookup> load_reference_speed(const std::string& path, const RobotConfig& config) {
  auto parsed = parse_toml_file(path);
  if (!parsed) return parsed.error();
  const toml::table& root = **parsed;
  const std::string friction(to_string(config.friction.model));
  const std::string name = config.name() + "." + friction;
  ReferenceLookup lookup;
  const toml::table* robot = root[config.name()].as_table();
  const toml::table* entry = robot != nullptr ? (*robot)[friction].as_table() : nullptr;
  if (entry == nullptr) {
    lookup.why_none = "no reference gait for " + name + " in " + path +
                      (config.resizable() ? " (tools/sweep-reference --sizes " + std::to_string(config.module_count()) +
                                                " measures one for the robots in its list)"
                                          : " (tools/sweep-reference measures one once the body is in its list)");
    return lookup;
  }
  ConfigErrors errors;
  ReferenceSpeed reference;
  const toml::node* speed = entry->get("speed_mps");
  if (speed == nullptr || !speed->is_number()) {
    errors.add(position_of(speed != nullptr ? speed->source() : entry->source(), path), name + ".speed_mps",
               "missing or not a number");
  } else {
    reference.speed_mps = speed->value<double>().value_or(0.0);
  }
  if (const toml::node* net = entry->get("net_speed_mps"); net != nullptr) {
    if (!net->is_number()) {
      errors.add(position_of(net->source(), path), name + ".net_speed_mps", "not a number");
    } else {
      reference.net_speed_mps = net->value<double>();
    }
  }
  if (const toml::node* gait = entry->get("gait"); gait != nullptr && gait->is_string()) {
    reference.gait = gait->value<std::string>().value_or("");
  }
  if (const toml::node* body = entry->get("body"); body != nullptr) {
    if (const toml::table* table = body->as_table(); table == nullptr) {
      errors.add(position_of(body->source(), path), name + ".body", "not a table");
    } else {
      for (const auto& [key, value] : *table) {
        if (!value.is_number()) {
          errors.add(position_of(value.source(), path), name + ".body." + std::string(key.str()), "not a number");
        } else {
          reference.body.emplace_back(std::string(key.str()), value.value<double>().value_or(0.0));
        }
      }
    }
  }
  if (!errors.empty()) return Error{errors.joined()};
  if (const std::string differs = body_difference(reference.body, config); !differs.empty()) {
    lookup.why_none = "the reference gait for " + name + " was measured on another body: " + differs;
    return lookup;
  }
  lookup.reference = reference;
  return lookup;
}

std::string default_reference_speeds_path(const RobotConfig& config) {
  if (!config.source.empty()) {
    const std::filesystem::path beside = std::filesystem::path(config.source).parent_path() / "reference_speeds.toml";
    if (std::filesystem::exists(beside)) return beside.string();
  }
  return std::string(VERTEBRA_SOURCE_DIR) + "/configs/reference_speeds.toml";
}

}  // namespace vertebra::sim
