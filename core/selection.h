// Primitive selection (paper section 3.3.1) and feedback routing (section 3.3.2).
#pragma once
#include <cstddef>
#include <vector>

#include "core/lwl.h"
#include "core/sorted_rows.h"

namespace scaffold::core {

// log of the sum of the k largest unnormalised kernel values exp(-d_i) of a dataset at z,
// metric diag(s). -infinity for an empty dataset. The kernel is not normalised over the
// dataset: normalised weights would favour sparse datasets far from the query.
double selectionLogWeight(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, int k);

// What one query's selection leaves for the next: the rows nearest it in each dataset. Along a
// trajectory the next query is close, so those rows' distances bound its k-th smallest and the
// search starts from that bound. Only the work depends on the hint, never the result; rows no
// longer in a dataset (it was replaced) are ignored. One per execution: not shared by threads.
struct SelectionHint {
  std::vector<std::vector<std::size_t>> rows;  // per dataset
};

// Index of the dataset with the largest weight; empty datasets are never chosen; -1 if all empty.
// Ties go to the lower index. sorted (optional, one per dataset, null entries allowed): each
// dataset's rows sorted by a column (SortedRows of that very matrix), which a hinted search
// narrows to a window of; like the hint, it changes the work, never the result. A sorted copy
// with another row count than its dataset is not used; one of another matrix with the same
// count would give wrong weights (the Learner builds each copy from its dataset only).
int selectDataset(const std::vector<const ObsMatrix*>& datasets, const Obs& z, const InvBandwidth& s, int k,
                  std::vector<double>* log_weights = nullptr, SelectionHint* hint = nullptr,
                  const std::vector<const SortedRows*>* sorted = nullptr);

// Routing of one feedback-corrected point, for N primitives (datasets 0..N-1 primitive,
// N..2N-1 feedback). Phase 1 always returns `selected`. In phase 2 a point predicted by
// primitive j goes to j if strongly supported, else to j+N; a point predicted by a feedback
// policy stays with it.
int routeTarget(int selected, bool strong, int n_primitives, int phase);

// log sum_{j<k} exp(-d_j) over the k smallest entries of d (all of d if it is shorter),
// found in one pass. -infinity for an empty or all-infinite d.
double logSumExpSmallest(const double* d, Eigen::Index n, int k);
// The same over the distances from z to the rows of Z (rows [skip_begin, skip_end) left out),
// by the vectorised kernel without storing the distances.
double logSumExpSmallest(const ObsMatrix& Z, const Obs& z, const InvBandwidth& s, int k, std::size_t skip_begin = 0,
                         std::size_t skip_end = 0);

}  // namespace scaffold::core
