// Datasets of observation-action pairs, each point tagged with where it came from.
#pragma once
#include <string>
#include <vector>

#include "core/types.h"

namespace scaffold::core {

// Demo: a demonstration's step; Credit / Operator: a feedback item's point; Label: the action a
// teacher labelled at an observation a practice run visited (DAgger); Intervention: a step a
// teacher drove after taking over a practice run (HG-DAgger).
enum class OriginKind { Demo = 0, Credit = 1, Operator = 2, Label = 3, Intervention = 4 };

struct Origin {
  OriginKind kind = OriginKind::Demo;
  int op = -1;     // advice-operator id 0..8 when kind == Operator, else -1
  int param = -1;  // operator parameter index (see operators.h), else -1
  int run = -1;    // practice run id (history) the point was made from; demo id for demos
  bool operator==(const Origin&) const = default;
};

struct DataPoint {
  Obs z;
  Act a;
  Origin origin;
  bool operator==(const DataPoint& o) const { return z == o.z && a == o.a && origin == o.origin; }
};

struct Dataset {
  std::string name;
  std::vector<DataPoint> points;

  std::size_t size() const { return points.size(); }
  bool empty() const { return points.empty(); }
  // Removes every point whose origin matches kind and run (e.g. one demonstration).
  std::size_t removeRun(OriginKind kind, int run);
  bool operator==(const Dataset&) const = default;
};

// Counts of points per origin: demo, credit, and each operator 0..8.
struct OriginBreakdown {
  std::size_t demo = 0, credit = 0, label = 0, intervention = 0;
  std::array<std::size_t, 9> op{};
};
OriginBreakdown breakdown(const Dataset& d);

}  // namespace scaffold::core
