#include <flexflight/modeldesc/file_limits.hpp>

#include <cstdlib>
#include <stdexcept>
#include <system_error>

namespace ff::md {

std::uintmax_t max_file_bytes() {
  if (const char* env = std::getenv("FF_MAX_FILE_BYTES"); env != nullptr && *env != '\0') {
    char* end = nullptr;
    const unsigned long long v = std::strtoull(env, &end, 10);
    if (end != nullptr && *end == '\0' && v > 0) return v;
  }
  return kDefaultMaxFileBytes;
}

void require_regular_file(const std::filesystem::path& file) {
  std::error_code ec;
  const auto status = std::filesystem::status(file, ec);
  if (ec || !std::filesystem::exists(status))
    throw std::runtime_error(file.string() + ": no such file");
  if (!std::filesystem::is_regular_file(status))
    throw std::runtime_error(file.string() + ": not a regular file");
  const std::uintmax_t size = std::filesystem::file_size(file, ec);
  const std::uintmax_t cap = max_file_bytes();
  if (ec) throw std::runtime_error(file.string() + ": cannot read its size");
  if (size > cap)
    throw std::runtime_error(file.string() + ": " + std::to_string(size) +
                             " bytes, more than the limit of " + std::to_string(cap) +
                             " (raise it with the environment variable FF_MAX_FILE_BYTES)");
}

}  // namespace ff::md
