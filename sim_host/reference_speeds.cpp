#include "sim_host/reference_speeds.hpp"

#include <filesystem>

#include "sim_host/toml_reader.hpp"

namespace vertebra::sim {

Result<std::optional<ReferenceSpeed>> load_reference_speed(const std::string& path, const RobotConfig& config) {
  auto parsed = parse_toml_file(path);
  if (!parsed) return parsed.error();
  const toml::table& root = **parsed;
  const toml::table* robot = root[config.name()].as_table();
  if (robot == nullptr) return std::optional<ReferenceSpeed>{};
  const std::string friction(to_string(config.friction.model));
  const toml::table* entry = (*robot)[friction].as_table();
  if (entry == nullptr) return std::optional<ReferenceSpeed>{};
  ConfigErrors errors;
  const toml::node* speed = entry->get("speed_mps");
  const std::string key = config.name() + "." + friction + ".speed_mps";
  ReferenceSpeed reference;
  if (speed == nullptr || !speed->is_number()) {
    errors.add(position_of(speed != nullptr ? speed->source() : entry->source(), path), key, "missing or not a number");
  } else {
    reference.speed_mps = speed->value<double>().value_or(0.0);
  }
  if (const toml::node* net = entry->get("net_speed_mps"); net != nullptr) {
    if (!net->is_number()) {
      errors.add(position_of(net->source(), path), config.name() + "." + friction + ".net_speed_mps", "not a number");
    } else {
      reference.net_speed_mps = net->value<double>();
    }
  }
  if (const toml::node* gait = entry->get("gait"); gait != nullptr && gait->is_string()) {
    reference.gait = gait->value<std::string>().value_or("");
  }
  if (!errors.empty()) return Error{errors.joined()};
  return std::optional<ReferenceSpeed>{reference};
}

std::string default_reference_speeds_path(const RobotConfig& config) {
  if (!config.source.empty()) {
    const std::filesystem::path beside = std::filesystem::path(config.source).parent_path() / "reference_speeds.toml";
    if (std::filesystem::exists(beside)) return beside.string();
  }
  return std::string(VERTEBRA_SOURCE_DIR) + "/configs/reference_speeds.toml";
}

}  // namespace vertebra::sim
