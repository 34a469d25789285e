// Strong index types: a site of the input, never a bare int (STYLE.md 7).
#pragma once

#include <cstdint>
#include <functional>
#include <ostream>

namespace flowcert {

template <class Tag>
class StrongId {
 public:
  constexpr StrongId() = default;
  constexpr explicit StrongId(std::uint32_t value) : value_(value) {}
  constexpr std::uint32_t value() const { return value_; }
  friend constexpr bool operator==(StrongId a, StrongId b) { return a.value_ == b.value_; }
  friend constexpr bool operator!=(StrongId a, StrongId b) { return a.value_ != b.value_; }
  friend constexpr bool operator<(StrongId a, StrongId b) { return a.value_ < b.value_; }
  friend std::ostream& operator<<(std::ostream& out, StrongId id) { return out << id.value_; }

 private:
  std::uint32_t value_ = 0;
};

struct SiteTag {};
/// Index of an input site (0-based, in input order).
using SiteId = StrongId<SiteTag>;

}  // namespace flowcert
