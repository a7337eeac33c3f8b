#include "sim_host/hil/provisioning_file.hpp"

#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "sim_host/lockstep/learn_runner.hpp"

namespace vertebra::sim::hil {

Result<app::Provisioning> node_provisioning(const app::RobotProfile& robot, int module, std::uint64_t run_seed,
                                            std::uint32_t cycle_timeout_us) {
  if (module < 1 || module > robot.modules) {
    return Error{"--id " + std::to_string(module) + ": the robot has modules 1.." + std::to_string(robot.modules)};
  }
  app::Provisioning p;
  p.profile = robot;
  p.profile.cycle_timeout_us = cycle_timeout_us;
  p.module = static_cast<std::uint8_t>(module);
  p.node_seed = lockstep::module_seed(run_seed, module);
  return p;
}

Result<void> write_provisioning_file(const std::string& path, const app::Provisioning& provisioning) {
  std::array<std::uint8_t, app::kMaxProvisioningBytes> bytes{};
  const std::size_t size = app::encode_provisioning(provisioning, bytes.data(), bytes.size());
  if (size == 0) return Error{path + ": the provisioning record does not fit its buffer"};
  app::Provisioning check;
  app::ProvisioningDetail detail;
  const app::ProvisioningError e = app::decode_provisioning(bytes.data(), size, check, &detail);
  if (e != app::ProvisioningError::kOk) {
    std::string why = app::to_string(e);
    if (e == app::ProvisioningError::kBadProfile) why += std::string(": ") + app::to_string(detail.profile);
    if (e == app::ProvisioningError::kBadField) why += " (byte " + std::to_string(detail.offset) + ")";
    return Error{path + ": not written, module " + std::to_string(provisioning.module) + " would refuse it: " + why};
  }
  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return Error{path + ": cannot create the file: " + std::strerror(errno)};
  const bool written = std::fwrite(bytes.data(), 1, size, file) == size;
  const int write_errno = errno;
  const bool closed = std::fclose(file) == 0;
  if (written && closed) return {};
  const std::string reason = std::strerror(!written ? write_errno : errno);
  (void)std::remove(path.c_str());  // best effort: a part of a record is no record; the error is the write's
  return Error{path + ": cannot write the file: " + reason};
}

}  // namespace vertebra::sim::hil
