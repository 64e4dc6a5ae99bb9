// Limits on the files the project reads (FMU file parameters, model
// descriptions, SSP files, archive entries): regular files only, at most
// max_file_bytes() each. The environment variable FF_MAX_FILE_BYTES (bytes)
// raises or lowers the limit for the FMUs and the master alike.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>

namespace ff::md {

constexpr std::uintmax_t kDefaultMaxFileBytes = std::uintmax_t{64} << 20;  // 64 MiB

// FF_MAX_FILE_BYTES when set to a positive integer, else kDefaultMaxFileBytes.
std::uintmax_t max_file_bytes();

// Throws std::runtime_error naming `file` (as given) when it is not a regular
// file (symlinks followed: no device, FIFO or folder) or is too large.
void require_regular_file(const std::filesystem::path& file);

}  // namespace ff::md
