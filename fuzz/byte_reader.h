// A cursor over the fuzzer's bytes: every read is defined (zeros once the input is exhausted),
// so any byte string decodes to some input and libFuzzer's mutations stay meaningful.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace flowcert::fuzz {

class ByteReader {
 public:
  ByteReader(const std::uint8_t* data, std::size_t size) : data_(data), size_(size) {}

  bool exhausted() const { return position_ >= size_; }
  std::size_t remaining() const { return exhausted() ? 0 : size_ - position_; }
  std::uint8_t byte() { return exhausted() ? 0 : data_[position_++]; }
  /// An integer in [lo, hi] (hi − lo < 256).
  int in_range(int lo, int hi) { return lo + static_cast<int>(byte() % static_cast<unsigned>(hi - lo + 1)); }
  /// The unread bytes as text.
  std::string rest_as_text() {
    std::string text(reinterpret_cast<const char*>(data_) + position_, remaining());
    position_ = size_;
    return text;
  }

 private:
  const std::uint8_t* data_;
  std::size_t size_;
  std::size_t position_ = 0;
};

}  // namespace flowcert::fuzz
