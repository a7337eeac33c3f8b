// Where the module's provisioning record (firmware/app/provisioning_record.hpp) lives on the mps2-an386: a page
// of its flash at 1.5 MiB, past the image and the storage sectors, as a factory programmer would write it on a
// real module. The host needs the address too (it tells QEMU where to load the record), so it stands alone.
#pragma once

#include <cstddef>
#include <cstdint>

namespace vertebra::board {

inline constexpr std::uintptr_t kProvisioningBase = 0x00180000u;
inline constexpr std::size_t kProvisioningPageBytes = 8u * 1024u;

}  // namespace vertebra::board
