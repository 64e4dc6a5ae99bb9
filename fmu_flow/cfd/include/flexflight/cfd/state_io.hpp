#pragma once
// Byte buffers for saving and restoring a solver's whole state (FMU state for iterative
// coupling): plain values and vectors of trivially copyable values, in native byte order.
#include <cstddef>
#include <cstring>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <vector>

namespace ff::cfd {

/// Values stored as their bytes: trivially copyable ones, and fixed-size Eigen vectors (plain
/// arrays of doubles, not trivially copyable under some Eigen configurations).
template <class T>
inline constexpr bool kRawBytes = std::is_trivially_copyable_v<T> ||
                                  (std::is_trivially_destructible_v<T> &&
                                   std::is_standard_layout_v<T>);

class StateWriter {
 public:
  template <class T>
  void put(const T& v) {
    static_assert(kRawBytes<T>);
    append(&v, sizeof(T));
  }
  template <class T>
  void put_vector(const std::vector<T>& v) {
    put(static_cast<std::size_t>(v.size()));
    if (!v.empty()) append(v.data(), v.size() * sizeof(T));
  }
  [[nodiscard]] std::vector<char>& bytes() { return bytes_; }

 private:
  void append(const void* p, std::size_t n) {
    const std::size_t old = bytes_.size();
    bytes_.resize(old + n);
    std::memcpy(bytes_.data() + old, p, n);
  }
  std::vector<char> bytes_;
};

class StateReader {
 public:
  explicit StateReader(const std::vector<char>& bytes) : bytes_(bytes) {}
  template <class T>
  T get() {
    static_assert(kRawBytes<T>);
    T v;
    take(&v, sizeof(T));
    return v;
  }
  template <class T>
  void get_vector(std::vector<T>& v) {
    const auto n = get<std::size_t>();
    if (n > (bytes_.size() - pos_) / sizeof(T))  // sizeof(T) >= 1 for every object type
      throw std::runtime_error("CFD state: vector of " + std::to_string(n) +
                               " entries exceeds the saved bytes");
    v.resize(n);
    if (n > 0) take(v.data(), n * sizeof(T));
  }
  [[nodiscard]] bool at_end() const { return pos_ == bytes_.size(); }

 private:
  void take(void* p, std::size_t n) {
    if (pos_ + n > bytes_.size()) throw std::runtime_error("CFD state: truncated");
    std::memcpy(p, bytes_.data() + pos_, n);
    pos_ += n;
  }
  const std::vector<char>& bytes_;
  std::size_t pos_ = 0;
};

}  // namespace ff::cfd
