#include "sim/learner_tape.h"

#include <algorithm>
#include <stdexcept>

namespace scaffold::sim {

void LearnerTape::record(const core::Learner& l) {
  const auto n = static_cast<std::size_t>(l.datasetCount());
  if (!entries_.empty() && n != live_.size()) throw std::logic_error("LearnerTape: the number of datasets changed");
  live_.resize(n);
  Entry e;
  for (std::size_t j = 0; j < n; ++j) {
    const core::Dataset& d = l.dataset(static_cast<int>(j));
    std::vector<core::DataPoint>& old = live_[j].points;
    // The length over which the new points agree with the copy kept so far.
    const std::size_t m = std::min(old.size(), d.size());
    const std::size_t same = static_cast<std::size_t>(
        std::mismatch(old.begin(), old.begin() + static_cast<std::ptrdiff_t>(m), d.points.begin()).first - old.begin());
    // Earlier records that reach past it keep what they would lose.
    for (Entry& r : entries_) {
      if (r.shared[j] <= same) continue;
      std::vector<core::DataPoint> own(old.begin() + static_cast<std::ptrdiff_t>(same),
                                       old.begin() + static_cast<std::ptrdiff_t>(r.shared[j]));
      own.insert(own.end(), r.tail[j].begin(), r.tail[j].end());
      r.tail[j] = std::move(own);
      r.shared[j] = same;
    }
    live_[j].name = d.name;
    old.resize(same);
    old.insert(old.end(), d.points.begin() + static_cast<std::ptrdiff_t>(same), d.points.end());
    e.shared.push_back(d.size());
    e.tail.emplace_back();
    e.bandwidths.push_back(l.bandwidth(static_cast<int>(j)));
  }
  e.selection = l.selectionBandwidth();
  entries_.push_back(std::move(e));
}

core::Dataset LearnerTape::dataset(std::size_t k, int j) const {
  const Entry& e = entries_.at(k);
  const auto u = static_cast<std::size_t>(j);
  core::Dataset d;
  d.name = live_.at(u).name;
  d.points.assign(live_[u].points.begin(), live_[u].points.begin() + static_cast<std::ptrdiff_t>(e.shared[u]));
  d.points.insert(d.points.end(), e.tail[u].begin(), e.tail[u].end());
  return d;
}

core::Learner LearnerTape::rebuild(const core::Learner& base, std::size_t k) const {
  const Entry& e = entries_.at(k);
  core::Learner l = base;
  for (int j = 0; j < l.datasetCount(); ++j) {
    const auto u = static_cast<std::size_t>(j);
    l.setDataset(j, dataset(k, j));
    l.setBandwidth(j, e.bandwidths[u]);
  }
  l.setSelectionBandwidth(e.selection);
  l.update();
  return l;
}

}  // namespace scaffold::sim
