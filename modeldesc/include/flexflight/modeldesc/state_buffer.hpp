// Bounds-checked byte buffers for FMU state serialization. A reader throws
// std::runtime_error on truncated data and on a bool byte other than 0 or 1.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ff::md {

class ByteWriter {
 public:
  template <class T>
  void put(const T& value) {
    static_assert(std::is_trivially_copyable_v<T>);
    append(&value, sizeof(T));
  }
  void put_string(const std::string& s) {
    put<std::uint64_t>(s.size());
    append(s.data(), s.size());
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    static_assert(std::is_trivially_copyable_v<T>);
    put<std::uint64_t>(v.size());
    append(v.data(), v.size() * sizeof(T));
  }
  void put_bytes(const std::vector<char>& b) { put_vector(b); }
  void reserve(std::size_t n) { bytes_.reserve(n); }
  const std::vector<char>& bytes() const { return bytes_; }
  std::vector<char> take() { return std::move(bytes_); }

 private:
  // resize + memcpy rather than insert: GCC 12 warns falsely on the latter.
  void append(const void* p, std::size_t n) {
    if (n == 0) return;
    const std::size_t old = bytes_.size();
    bytes_.resize(old + n);
    std::memcpy(bytes_.data() + old, p, n);
  }
  std::vector<char> bytes_;
};

class ByteReader {
 public:
  ByteReader(const char* data, std::size_t size) : data_(data), size_(size) {}
  explicit ByteReader(const std::vector<char>& v) : ByteReader(v.data(), v.size()) {}

  template <class T>
  T get() {
    static_assert(std::is_trivially_copyable_v<T>);
    need(sizeof(T));
    if constexpr (std::is_same_v<T, bool>) {
      const auto byte = static_cast<unsigned char>(data_[pos_++]);
      if (byte > 1) throw std::runtime_error("FMU state data holds a bool that is neither 0 nor 1");
      return byte == 1;
    } else {
      T value;
      std::memcpy(&value, data_ + pos_, sizeof(T));
      pos_ += sizeof(T);
      return value;
    }
  }
  std::string get_string() {
    const auto n = get<std::uint64_t>();
    need(n);
    std::string s(data_ + pos_, static_cast<std::size_t>(n));
    pos_ += static_cast<std::size_t>(n);
    return s;
  }
  template <class T>
  std::vector<T> get_vector() {
    const auto n = get<std::uint64_t>();
    if (n > (size_ - pos_) / sizeof(T)) throw std::runtime_error("FMU state data is truncated");
    std::vector<T> v(static_cast<std::size_t>(n));
    if (n == 0) return v;  // v.data() may be null: no memcpy
    std::memcpy(v.data(), data_ + pos_, v.size() * sizeof(T));
    pos_ += v.size() * sizeof(T);
    return v;
  }
  std::vector<char> get_bytes() { return get_vector<char>(); }
  bool at_end() const { return pos_ == size_; }
  std::size_t remaining() const { return size_ - pos_; }
  // Throws naming `what` when bytes are left over.
  void expect_end(const char* what) const {
    if (!at_end())
      throw std::runtime_error(std::string(what) + " has " + std::to_string(remaining()) +
                               " trailing bytes");
  }

 private:
  void need(std::size_t n) const {
    if (n > size_ - pos_) throw std::runtime_error("FMU state data is truncated");
  }
  const char* data_;
  std::size_t size_;
  std::size_t pos_ = 0;
};

}  // namespace ff::md
