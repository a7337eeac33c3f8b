// A translation unit for the analysers only (tools/static-analysis/run): the firmware's header-only templates
// instantiated whole, with the storage a module uses (two sectors of NOR flash) and minimal port, joint and
// clock types, so that clang-tidy and cppcheck see every member of the module node and its parts, the learner and
// its parts, the learner image, the provisioning record, the serial CAN bus and the joint on it, and the storage under the firmware's own flags (no
// exceptions, no RTTI, no OS header), not just the members some test happens to call. Not built by CMake.
#include <cstddef>
#include <cstdint>

#include "firmware/app/learner_image.hpp"
#include "firmware/app/module_node.hpp"
#include "firmware/app/provisioning_record.hpp"
#include "firmware/app/robot_profile.hpp"
#include "firmware/core/learner.hpp"
#include "hal/bus_joint_io.hpp"
#include "hal/can_port.hpp"
#include "hal/emulated_flash.hpp"
#include "hal/serial_can_bus.hpp"
#include "hal/joint_io.hpp"
#include "hal/two_sector_storage.hpp"

namespace vertebra::analysis {

struct Port {
  hal::SendStatus send(const protocol::CanFrame& frame);
  bool receive(protocol::CanFrame& out);
  bool set_filters(const hal::CanFilter* filters, std::uint8_t count);
  hal::CanPortCounters counters() const;
};
struct Joint {
  hal::JointReading read();
  hal::JointStatus set_targets(const hal::JointTargets& targets, std::uint32_t cycle);
};
struct Clock {
  std::uint64_t now_us() const;
};
using Store = hal::TwoSectorStorage<hal::EmulatedFlash>;
struct Serial {
  bool read_byte(std::uint8_t& byte);
  bool write(const char* data, std::size_t size);
};
using SerialBus = hal::SerialCanBus<Serial, 2, 64>;

}  // namespace vertebra::analysis

namespace vertebra {

template class hal::TwoSectorStorage<hal::EmulatedFlash>;
template class core::Learner<app::Cap>;
template class core::LearnerScope<app::Cap>;
template class core::RuleTable<app::Cap>;
template class core::Search<app::Cap>;
template class app::NodePersistence<analysis::Store>;
template class app::ModuleNode<analysis::Port, analysis::Joint, analysis::Clock, analysis::Store>;
template class hal::SerialCanBus<analysis::Serial, 2, 64>;
template class hal::BusJointIo<analysis::SerialBus::Port>;
template class app::ModuleNode<analysis::SerialBus::Port, hal::BusJointIo<analysis::SerialBus::Port>, analysis::Clock,
                               analysis::Store>;
template app::ImageResult app::save_learner_image<app::Cap, analysis::Store>(const core::Learner<app::Cap>&,
                                                                             std::uint32_t, analysis::Store&);
template app::ImageResult app::load_learner_image<app::Cap, analysis::Store>(analysis::Store&, std::uint32_t,
                                                                             core::Learner<app::Cap>&);

}  // namespace vertebra
