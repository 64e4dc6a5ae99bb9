// The byte layout of a serialized FMU state (fmi2GetFMUstate,
// fmi2SerializeFMUstate): a versioned header, a CRC-32 (zlib) over all that
// follows it, then sections each with its own size:
//   u32 magic "FFST" | u32 version | u32 crc32 | u64 payload size |
//   payload = string GUID, then per section: u64 size, bytes.
// unframe checks all of it (and that nothing trails) before it returns.
#pragma once

#include <flexflight/modeldesc/state_buffer.hpp>

#include <string>
#include <vector>

namespace ff::fmi {

constexpr std::uint32_t kStateMagic = 0x54534646;  // "FFST"
constexpr std::uint32_t kStateVersion = 2;

std::vector<char> frame_state(const std::string& guid,
                              const std::vector<std::vector<char>>& sections);

// The sections of `bytes`; std::runtime_error saying what is wrong (not an
// FMU state, version, checksum, GUID, section sizes, trailing bytes).
std::vector<std::vector<char>> unframe_state(const std::vector<char>& bytes,
                                             const std::string& guid, std::size_t n_sections);

}  // namespace ff::fmi
