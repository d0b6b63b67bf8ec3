#include "sim/track.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

#include "core/json_util.h"

namespace scaffold::sim {

using core::Node;

double Segment::arcLength() const { return type == Straight ? length : radius * std::abs(angle); }

const Region* Track::region(const std::string& name) const {
  auto it = regions_.find(name);
  return it == regions_.end() ? nullptr : &it->second;
}

namespace {


void buildSamples(const std::vector<Segment>& segs, Pose start, const TrackConfig& cfg, std::vector<TrackSample>& out,
                  double& length) {
  out.clear();
  const double h = cfg.sample_spacing;
  // Run-in: straight behind the start pose.
  const int n_in = static_cast<int>(std::ceil(cfg.run_in / h));
  for (int i = n_in; i >= 1; --i) {
    const double d = -i * h;
    out.push_back({{start.x + d * std::cos(start.theta), start.y + d * std::sin(start.theta)}, start.theta, d, 0.0});
  }
  double x = start.x, y = start.y, th = start.theta, s = 0;
  out.push_back({{x, y}, th, 0.0, 0.0});
  for (const Segment& seg : segs) {
    const double L = seg.arcLength();
    const int n = std::max(1, static_cast<int>(std::ceil(L / h)));
    const double step = L / n;
    const double k = seg.type == Segment::Arc ? (seg.angle > 0 ? 1.0 : -1.0) / seg.radius : 0.0;
    const double x0 = x, y0 = y, th0 = th;
    for (int i = 1; i <= n; ++i) {
      const double u = i * step;
      if (seg.type == Segment::Straight) {
        x = x0 + u * std::cos(th0), y = y0 + u * std::sin(th0);
      } else {
        // Exact circular arc: centre at distance R to the left (k > 0) or right.
        const double dth = k * u;
        x = x0 + (std::sin(th0 + dth) - std::sin(th0)) / k;
        y = y0 - (std::cos(th0 + dth) - std::cos(th0)) / k;
        th = th0 + dth;
      }
      out.push_back({{x, y}, th, s + u, k});
    }
    s += L;
    if (seg.type == Segment::Arc) th = th0 + k * L;
  }
  length = s;
  const int n_out = static_cast<int>(std::ceil(cfg.run_out / h));
  for (int i = 1; i <= n_out; ++i) {
    const double d = i * h;
    out.push_back({{x + d * std::cos(th), y + d * std::sin(th)}, th, s + d, 0.0});
  }
}

}  // namespace

Track Track::fromJson(const nlohmann::json& root, const std::string& source, const TrackConfig& cfg,
                      const std::string& pointer_prefix) {
  Track t;
  try {
    const Node n(root, "");
    n.requireObject();
    if (n.at("format").string() != "scaffold-track") n.at("format").fail("not a Scaffold track (expected \"scaffold-track\")");
    const Node v = n.at("version");
    if (!v.raw().is_number_integer()) v.fail(std::string("expected an integer, found ") + v.raw().type_name());
    const bool positive = v.raw().is_number_unsigned() ? v.raw().get<unsigned long long>() >= 1 : v.raw().get<long long>() >= 1;
    if (positive && v.raw() != 1)
      v.fail("written by a newer Scaffold (track format version " + v.raw().dump() +
             "; this program reads version 1): update Scaffold to open it");
    if (!positive) v.fail("unknown track format version " + v.raw().dump());
    t.json_ = root;
    t.name_ = n.has("name") ? n.at("name").label() : "track";
    t.width_ = n.at("width").number(0.1, 100);
    t.robot_radius_ = n.at("robot_radius").number(0, 50);
    if (!(t.width_ > 2 * t.robot_radius_))
      n.at("width").fail("width must exceed twice the robot radius (" + std::to_string(2 * t.robot_radius_) + " m)");
    const Node st = n.at("start");
    Pose start{st.at("x").number(-1e5, 1e5), st.at("y").number(-1e5, 1e5), st.at("heading_deg").number(-3600, 3600) * kDeg};
    const Node segs = n.at("segments");
    const std::size_t ns = segs.arraySize(10000);
    if (ns == 0) segs.fail("needs at least one segment");
    double total = 0;
    for (std::size_t i = 0; i < ns; ++i) {
      const Node g = segs.at(i);
      Segment seg;
      const std::string type = g.at("type").string();
      if (type == "straight") {
        seg.type = Segment::Straight;
        seg.length = g.at("length").number(0.01, 10000);
      } else if (type == "arc") {
        seg.type = Segment::Arc;
        seg.radius = g.at("radius").number(0.01, 10000);
        seg.angle = g.at("angle_deg").number(-3600, 3600) * kDeg;
        if (std::abs(seg.angle) < 1e-6) g.at("angle_deg").fail("arc angle must not be zero");
        if (!(seg.radius > t.width_ / 2))
          g.at("radius").fail("arc radius must exceed half the track width (" + std::to_string(t.width_ / 2) + " m)");
      } else {
        g.at("type").fail("unknown segment type " + core::quoteForMessage(type) + " (expected \"straight\" or \"arc\")");
      }
      total += seg.arcLength();
      t.segments_.push_back(seg);
    }
    if (total > 10000) segs.fail("track is longer than 10 km");
    t.spacing_ = cfg.sample_spacing;
    buildSamples(t.segments_, start, cfg, t.samples_, t.length_);
    t.start_s_ = n.numberOr("start_line", 0.0, 0.0, t.length_);
    t.finish_s_ = n.numberOr("finish_line", t.length_, 0.0, t.length_);
    if (!(t.finish_s_ > t.start_s_ + 1.0)) n.fail("finish line must lie at least 1 m after the start line");
    if (n.has("regions")) {
      const Node r = n.at("regions");
      r.requireObject();
      if (r.raw().size() > 1000) r.fail("too many regions");
      for (auto it = r.raw().begin(); it != r.raw().end(); ++it) {
        const Node g = r.at(it.key());
        // A region's name is printed (reports, the window) and chosen by name (--region):
        // one line without | or `, and not "full", which names the whole track.
        if (const std::string problem = core::labelProblem(it.key()); !problem.empty())
          g.fail("the region's name " + core::quoteForMessage(it.key()) + " " + problem);
        if (it.key() == "full") g.fail("a region may not be named \"full\": that names the whole track");
        Region reg{g.at("from").number(0, t.length_), g.at("to").number(0, t.length_)};
        if (!(reg.to > reg.from + 0.5)) g.at("to").fail("region must end at least 0.5 m after it starts");
        t.regions_[it.key()] = reg;
      }
    }
    // Borders.
    const double hv = t.width_ / 2, hc = t.freeHalfWidth();
    for (const auto& sm : t.samples_) {
      const double nx = -std::sin(sm.heading), ny = std::cos(sm.heading);
      t.left_.push_back({sm.p.x + hv * nx, sm.p.y + hv * ny});
      t.right_.push_back({sm.p.x - hv * nx, sm.p.y - hv * ny});
      t.left_c_.push_back({sm.p.x + hc * nx, sm.p.y + hc * ny});
      t.right_c_.push_back({sm.p.x - hc * nx, sm.p.y - hc * ny});
    }
    // The course must not run into itself: centreline points far apart along the track
    // must be more than a track width apart in the plane (checked on a 0.25 m sampling, with
    // a grid of cells one separation wide so the check is linear in the track length).
    const std::size_t stride = std::max<std::size_t>(1, static_cast<std::size_t>(0.25 / cfg.sample_spacing));
    const double min_sep = t.width_ + 0.05;
    std::unordered_map<long long, std::vector<std::size_t>> grid;
    auto key = [&](double x, double y) {
      return (static_cast<long long>(std::floor(x / min_sep)) << 32) ^ (static_cast<long long>(std::floor(y / min_sep)) & 0xffffffffLL);
    };
    for (std::size_t i = 0; i < t.samples_.size(); i += stride) grid[key(t.samples_[i].p.x, t.samples_[i].p.y)].push_back(i);
    for (std::size_t i = 0; i < t.samples_.size(); i += stride) {
      const auto& a = t.samples_[i];
      const long long cx = static_cast<long long>(std::floor(a.p.x / min_sep)), cy = static_cast<long long>(std::floor(a.p.y / min_sep));
      for (long long dx = -1; dx <= 1; ++dx)
        for (long long dy = -1; dy <= 1; ++dy) {
          auto it = grid.find(((cx + dx) << 32) ^ ((cy + dy) & 0xffffffffLL));
          if (it == grid.end()) continue;
          for (std::size_t j : it->second) {
            const auto& b = t.samples_[j];
            if (j <= i || b.s - a.s < 2.5 * t.width_) continue;
            const double d = std::hypot(a.p.x - b.p.x, a.p.y - b.p.y);
            if (d < min_sep) {
              char buf[200];
              std::snprintf(buf, sizeof buf, "the course overlaps itself: s = %.2f m and s = %.2f m are %.2f m apart",
                            a.s, b.s, d);
              segs.fail(buf);
            }
          }
        }
    }
  } catch (const core::JsonSyntaxError& e) {  // placed by line and column, not by pointer
    throw std::runtime_error(source + ": " + e.what());
  } catch (const core::LoadError& e) {
    const std::string ptr = pointer_prefix + e.pointer();
    throw std::runtime_error(source + ": " + (ptr.empty() ? "" : ptr + ": ") + e.problem());
  }
  return t;
}

Track Track::load(const std::string& path, const TrackConfig& cfg) {
  return fromJson(core::parseJsonFile(path, kMaxFileBytes, kMaxElements, kMaxValues), path, cfg);
}

Pose Track::poseAt(double s) const {
  const double s0 = samples_.front().s;
  double u = (s - s0) / spacing_;
  u = std::clamp(u, 0.0, static_cast<double>(samples_.size() - 1));
  std::size_t i = static_cast<std::size_t>(std::floor(u));
  if (i + 1 >= samples_.size()) i = samples_.size() - 2;
  // Arc-length spacing differs per segment; search locally for the bracketing pair.
  while (i > 0 && samples_[i].s > s) --i;
  while (i + 2 < samples_.size() && samples_[i + 1].s < s) ++i;
  const auto &a = samples_[i], &b = samples_[i + 1];
  const double f = std::clamp((s - a.s) / std::max(1e-12, b.s - a.s), 0.0, 1.0);
  // Headings: interpolate the difference (wrap-safe since neighbours differ little).
  return {a.p.x + f * (b.p.x - a.p.x), a.p.y + f * (b.p.y - a.p.y), a.heading + f * (b.heading - a.heading)};
}

std::pair<Vec2, Vec2> Track::lineAt(double s) const {
  const Pose p = poseAt(s);
  const double nx = -std::sin(p.theta), ny = std::cos(p.theta), h = width_ / 2;
  return {{p.x + h * nx, p.y + h * ny}, {p.x - h * nx, p.y - h * ny}};
}

Track::Projection Track::project(double x, double y, const Projection* hint, double window) const {
  std::size_t lo = 0, hi = samples_.size() - 1;
  if (hint) {
    const auto w = static_cast<std::size_t>(window / spacing_) + 1;
    lo = hint->index > w ? hint->index - w : 0;
    hi = std::min(samples_.size() - 1, hint->index + w);
  }
  std::size_t best = lo;
  double bd = std::numeric_limits<double>::infinity();
  for (std::size_t i = lo; i <= hi; ++i) {
    const double d = (samples_[i].p.x - x) * (samples_[i].p.x - x) + (samples_[i].p.y - y) * (samples_[i].p.y - y);
    if (d < bd) bd = d, best = i;
  }
  // Refine on the segment to the better neighbour.
  Projection pr;
  pr.index = best;
  double bs = samples_[best].s, blat = 0;
  double bestd = std::numeric_limits<double>::infinity();
  for (int side : {-1, 1}) {
    const long j = static_cast<long>(best) + side;
    if (j < 0 || j >= static_cast<long>(samples_.size())) continue;
    const auto &a = samples_[std::min(best, static_cast<std::size_t>(j))], &b = samples_[std::max(best, static_cast<std::size_t>(j))];
    const double ex = b.p.x - a.p.x, ey = b.p.y - a.p.y, L2 = ex * ex + ey * ey;
    const double f = std::clamp(((x - a.p.x) * ex + (y - a.p.y) * ey) / std::max(L2, 1e-18), 0.0, 1.0);
    const double px = a.p.x + f * ex, py = a.p.y + f * ey;
    const double d = (x - px) * (x - px) + (y - py) * (y - py);
    if (d < bestd) {
      bestd = d;
      bs = a.s + f * (b.s - a.s);
      const double L = std::sqrt(std::max(L2, 1e-18));
      blat = (ex * (y - a.p.y) - ey * (x - a.p.x)) / L;  // cross product: + left
    }
  }
  pr.s = bs;
  pr.lateral = blat;
  return pr;
}

double Track::maxCurvature() const {
  double k = 0;
  for (const auto& s : samples_) k = std::max(k, std::abs(s.curvature));
  return k;
}

}  // namespace scaffold::sim
