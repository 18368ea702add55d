#pragma once

#include <cstddef>
#include <vector>

namespace rivage::flow::internal {

// Rows computed on demand into a few slots (row r in slot r mod their count) by a thread walking
// down an image: each row is computed once while the rows in use at a time span fewer rows
// than there are slots, and no image-sized buffer is written and read back.
template <typename T>
class RowCache {
 public:
  RowCache(int rows, size_t row_size)
      : row_size_(row_size), held_(rows, -1), data_(static_cast<size_t>(rows) * row_size) {}
  // compute(r, row) fills row r.
  template <typename Compute>
  const T* Get(int r, const Compute& compute) {
    const int slot = r % static_cast<int>(held_.size());
    T* row = data_.data() + static_cast<size_t>(slot) * row_size_;
    if (held_[slot] != r) {
      compute(r, row);
      held_[slot] = r;
    }
    return row;
  }

 private:
  size_t row_size_;
  std::vector<int> held_;
  std::vector<T> data_;
};

}  // namespace rivage::flow::internal
