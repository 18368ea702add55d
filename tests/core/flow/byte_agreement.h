#pragma once

#include <cstddef>
#include <cstdint>
#include <cstdlib>

namespace rivage::testing {

// How two byte buffers of one length agree: the largest difference and the share of equal
// bytes (the float descriptors and pyramid against the release's double arithmetic).
struct ByteAgreement {
  int max_difference = 0;
  double equal_share = 1;
  size_t differing = 0;  // bytes
};
inline ByteAgreement CompareBytes(const uint8_t* a, const uint8_t* b, size_t n) {
  ByteAgreement r;
  size_t equal = 0;
  for (size_t i = 0; i < n; ++i) {
    const int d = std::abs(int{a[i]} - int{b[i]});
    if (d > r.max_difference) r.max_difference = d;
    equal += d == 0;
  }
  r.differing = n - equal;
  r.equal_share = n > 0 ? static_cast<double>(equal) / static_cast<double>(n) : 1.0;
  return r;
}

}  // namespace rivage::testing
