#include "state_frame.hpp"

#include <zlib.h>

#include <algorithm>
#include <stdexcept>

namespace ff::fmi {

namespace {

std::uint32_t crc32_of(const char* data, std::size_t size) {
  uLong crc = crc32(0L, Z_NULL, 0);
  while (size > 0) {  // zlib takes uInt lengths
    const auto n = static_cast<uInt>(std::min<std::size_t>(size, 1u << 30));
    crc = crc32(crc, reinterpret_cast<const Bytef*>(data), n);
    data += n;
    size -= n;
  }
  return static_cast<std::uint32_t>(crc);
}

constexpr std::size_t kHeaderSize = 4 + 4 + 4 + 8;

}  // namespace

std::vector<char> frame_state(const std::string& guid,
                              const std::vector<std::vector<char>>& sections) {
  md::ByteWriter payload;
  payload.put_string(guid);
  for (const auto& s : sections) payload.put_bytes(s);
  const std::vector<char>& p = payload.bytes();
  md::ByteWriter out;
  out.put(kStateMagic);
  out.put(kStateVersion);
  out.put(crc32_of(p.data(), p.size()));
  out.put<std::uint64_t>(p.size());
  std::vector<char> bytes = out.take();
  bytes.insert(bytes.end(), p.begin(), p.end());
  return bytes;
}

std::vector<std::vector<char>> unframe_state(const std::vector<char>& bytes,
                                             const std::string& guid, std::size_t n_sections) {
  if (bytes.size() < kHeaderSize)
    throw std::runtime_error("FMU state of " + std::to_string(bytes.size()) +
                             " bytes is shorter than its header");
  md::ByteReader in(bytes);
  if (in.get<std::uint32_t>() != kStateMagic)
    throw std::runtime_error("not a flexflight FMU state");
  const auto version = in.get<std::uint32_t>();
  if (version != kStateVersion)
    throw std::runtime_error("FMU state of format version " + std::to_string(version) +
                             ", this FMU reads version " + std::to_string(kStateVersion));
  const auto crc = in.get<std::uint32_t>();
  const auto size = in.get<std::uint64_t>();
  if (size != in.remaining())
    throw std::runtime_error("FMU state: the header gives " + std::to_string(size) +
                             " payload bytes, there are " + std::to_string(in.remaining()));
  if (crc32_of(bytes.data() + kHeaderSize, in.remaining()) != crc)
    throw std::runtime_error("FMU state: CRC-32 checksum mismatch (the data are corrupted)");
  if (in.get_string() != guid)
    throw std::runtime_error("FMU state was saved by another model (GUID differs)");
  std::vector<std::vector<char>> sections;
  for (std::size_t k = 0; k < n_sections; ++k) sections.push_back(in.get_bytes());
  in.expect_end("the FMU state");
  return sections;
}

}  // namespace ff::fmi
