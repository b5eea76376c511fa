#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace brepscope::native {

/// CRC-32C (Castagnoli, reflected polynomial 0x82F63B78), the checksum of every section of
/// a native file: the CRC iSCSI, ext4 and Btrfs use, with a published check value
/// (crc32c("123456789") == 0xE3069283) and a hardware instruction. SSE 4.2's crc32 where
/// the CPU has it, else crc32c_portable(). `crc` continues a running checksum (0 to start).
std::uint32_t crc32c(std::string_view bytes, std::uint32_t crc = 0);
/// The same in software (slicing by eight bytes), on every CPU.
std::uint32_t crc32c_portable(std::string_view bytes, std::uint32_t crc = 0);

}  // namespace brepscope::native
