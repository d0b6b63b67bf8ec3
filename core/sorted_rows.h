// A dataset's observation rows sorted by one column, for bounded nearest-row searches. The
// scaled squared distance sum_c s_c (z_c - q_c)^2 is a sum of terms that are all >= 0, so a
// row whose term in the sorted column alone is above a bound cannot be within it: only the
// rows whose column value lies in a window around q's are looked at, and there they are
// contiguous. The distances are computed as for the stored rows, so a search over the window
// finds the same values as one over every row.
#pragma once
#include <cstddef>
#include <utility>
#include <vector>

#include "core/lwl.h"
#include "core/lwl_kernel.h"

namespace scaffold::core {

class SortedRows {
 public:
  SortedRows() = default;
  // Sorted by column `column`; rows whose value there is not a number go last, outside every
  // window (their distances are never below a bound either). A column outside [0, kObsDim),
  // such as narrowestColumn's -1, sorts nothing.
  SortedRows(const ObsMatrix& Z, int column);

  // The column that narrows a window most under the metric s: the largest s_c times the
  // column's variance. -1 for fewer than 2 rows or when no column has a positive product.
  static int narrowestColumn(const ObsMatrix& Z, const InvBandwidth& s);

  int column() const { return column_; }  // -1: no rows sorted
  std::size_t rows() const { return static_cast<std::size_t>(sorted_.rows()); }

  // Whether a window for this s_c and bound is exact: both, and bound / s_c, are finite normal
  // numbers far from underflow. Below that the kernel's term s_c * (t_c * t_c) can round to 0
  // (t_c * t_c underflows for |t_c| below about 1e-162) where the window's bound says it is
  // above the bound; the caller then searches every row.
  static bool windowExact(double s_c, double bound);
  // The sorted rows [lo, hi) that can have s_c (z_c - q_c)^2 <= bound in the sorted column c
  // (a few more, for rounding). Needs column() >= 0 and windowExact(s_c, bound).
  std::pair<std::size_t, std::size_t> window(double q_c, double s_c, double bound) const;
  // The kernel's view of the sorted rows [lo, hi).
  kernel::Columns columns(std::size_t lo, std::size_t hi) const;
  // The stored row a sorted row came from.
  std::size_t storedRow(std::size_t sorted_row) const { return stored_[sorted_row]; }

 private:
  int column_ = -1;
  ObsMatrix sorted_;
  std::vector<std::size_t> stored_;
  std::size_t numbers_ = 0;  // sorted rows whose column value is a number (they come first)
};

}  // namespace scaffold::core
