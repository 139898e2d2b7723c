// Reading plain CDR (XCDR1, little-endian), the counterpart of cdr_writer.hpp: each primitive
// aligned to its size from the start of the payload, after the 4-byte encapsulation header. Every
// read is bounds-checked; a short or malformed buffer sets failed() instead of reading past it.
#pragma once

#include <cstdint>
#include <cstring>
#include <span>
#include <string>
#include <type_traits>
#include <vector>

namespace robostral::recording {

class CdrReader {
 public:
  explicit CdrReader(std::span<const std::uint8_t> bytes) : bytes_(bytes) {
    // Only little-endian plain CDR (what our writer and ROS 2 on every target we run write).
    if (bytes_.size() < kHeader || bytes_[0] != 0x00 || bytes_[1] != 0x01) failed_ = true;
    at_ = kHeader;
  }

  template <typename T>
  requires std::is_arithmetic_v<T> T read() {
    T value{};
    align(sizeof(T));
    if (!take(sizeof(T))) return value;
    std::memcpy(&value, bytes_.data() + at_ - sizeof(T), sizeof(T));
    return value;
  }
  std::string read_string() {
    const auto length = read<std::uint32_t>();
    if (failed_ || length == 0 || !take(length)) {
      failed_ = true;
      return {};
    }
    // The length counts the terminating NUL.
    return std::string(reinterpret_cast<const char*>(bytes_.data() + at_ - length), length - 1);
  }
  std::vector<std::uint8_t> read_bytes() {
    const auto count = read<std::uint32_t>();
    if (failed_ || !take(count)) return {};
    return {bytes_.data() + at_ - count, bytes_.data() + at_};
  }
  std::uint32_t read_sequence_length() { return read<std::uint32_t>(); }

  bool failed() const { return failed_; }

 private:
  static constexpr std::size_t kHeader = 4;
  void align(std::size_t n) {
    const std::size_t offset = at_ - kHeader;
    at_ += (n - offset % n) % n;
  }
  bool take(std::size_t n) {
    if (failed_ || at_ > bytes_.size() || bytes_.size() - at_ < n) {
      failed_ = true;
      return false;
    }
    at_ += n;
    return true;
  }
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
  bool failed_ = false;
};

}  // namespace robostral::recording
