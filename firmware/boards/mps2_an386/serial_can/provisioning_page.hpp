// The provisioning page as the image reads it. Under QEMU the host puts the record there with `-device
// loader,file=RECORD,addr=<kProvisioningBase>,force-raw=on`; a page that holds no record reads as zeroes, which
// the decoder names.
#pragma once

#include <cstdint>

#include "firmware/app/provisioning_record.hpp"
#include "firmware/boards/mps2_an386/board_flash.hpp"
#include "firmware/boards/mps2_an386/serial_can/provisioning_address.hpp"

namespace vertebra::board {

static_assert(app::kMaxProvisioningBytes <= kProvisioningPageBytes, "a provisioning record must fit its page");
static_assert(kProvisioningBase >= kStorageFlashBase + kStorageSectors * kStorageSectorBytes,
              "the provisioning page must not overlap the storage sectors");

// The page's memory. The address is the board's memory map, not an object: the one place this cast is the point.
inline const std::uint8_t* provisioning_page() { return reinterpret_cast<const std::uint8_t*>(kProvisioningBase); }

}  // namespace vertebra::board
