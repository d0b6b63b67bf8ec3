#include "ui/track_layer.h"

#include <algorithm>
#include <cmath>

#include "ui/scene_renderer.h"

namespace scaffold::ui {

namespace {
// The largest distance of a vertex between `from` and `to` from the chord joining them.
double chordError(const std::vector<const std::vector<sim::Vec2>*>& lines, std::size_t from, std::size_t to) {
  double worst = 0;
  for (const auto* line : lines) {
    const auto& p = *line;
    const double dx = p[to].x - p[from].x, dy = p[to].y - p[from].y, l2 = dx * dx + dy * dy;
    for (std::size_t j = from + 1; j < to; ++j) {
      const double rx = p[j].x - p[from].x, ry = p[j].y - p[from].y;
      const double t = l2 > 0 ? std::clamp((rx * dx + ry * dy) / l2, 0.0, 1.0) : 0.0;
      worst = std::max(worst, std::hypot(rx - t * dx, ry - t * dy));
    }
  }
  return worst;
}
}  // namespace

std::vector<std::size_t> keptVertices(const std::vector<const std::vector<sim::Vec2>*>& lines, double tol,
                                      const std::vector<char>& forced) {
  const std::size_t n = lines.empty() ? 0 : lines.front()->size();
  std::vector<std::size_t> keep;
  if (n == 0) return keep;
  keep.push_back(0);
  // From each kept vertex, the polylines are followed along their first segment's direction;
  // a vertex is kept before any line strays more than 3.8 tol from that tangent (or turns back
  // along it). On an arc the chord then errs by a little under a quarter of that (s^2/8R
  // against s^2/2R): tol. Where the curve changes, a straight into a turn, the chord may err
  // more and is shortened until it does not. A straight stretch becomes one segment.
  std::size_t k = 0;
  std::vector<sim::Vec2> dir(lines.size());
  std::vector<double> reach(lines.size()), along(lines.size());
  const auto aim = [&](std::size_t from) {
    for (std::size_t l = 0; l < lines.size(); ++l) {
      const auto& p = *lines[l];
      const double dx = p[from + 1].x - p[from].x, dy = p[from + 1].y - p[from].y, d = std::hypot(dx, dy);
      dir[l] = d > 0 ? sim::Vec2{dx / d, dy / d} : sim::Vec2{0, 0};
      reach[l] = 0;
    }
  };
  if (n > 1) aim(0);
  for (std::size_t i = 1; i < n; ++i) {
    bool stray = false;
    for (std::size_t l = 0; l < lines.size() && !stray; ++l) {
      const auto& p = *lines[l];
      const double rx = p[i].x - p[k].x, ry = p[i].y - p[k].y;
      along[l] = dir[l].x * rx + dir[l].y * ry;
      // A zero direction (repeated vertices) keeps the next vertex.
      stray = std::abs(dir[l].x * ry - dir[l].y * rx) > 3.8 * tol || along[l] < reach[l] - tol || (dir[l].x == 0 && dir[l].y == 0);
    }
    if (!stray)
      for (std::size_t l = 0; l < lines.size(); ++l) reach[l] = std::max(reach[l], along[l]);
    if (stray && i - 1 > k) {
      std::size_t c = i - 1;
      while (c > k + 1 && chordError(lines, k, c) > tol) c = k + std::max<std::size_t>(1, (c - k) * 7 / 8);
      keep.push_back(k = c);
      aim(k);
      i = k;  // go on from the new vertex
      continue;
    }
    if (stray || i + 1 == n || (i < forced.size() && forced[i])) {
      keep.push_back(k = i);
      if (i + 1 < n) aim(k);
    }
  }
  return keep;
}

namespace {
Stroke stroke(const std::vector<sim::Vec2>& pts, Rgba c, float width, unsigned mode) {
  Stroke s{{}, c.r, c.g, c.b, c.a, width, mode};
  s.xy.reserve(2 * pts.size());
  for (const auto& p : pts) s.xy.push_back(static_cast<float>(p.x)), s.xy.push_back(static_cast<float>(p.y));
  return s;
}
}  // namespace

std::vector<Stroke> trackStrokes(const sim::Track& t, const std::string& highlight, double px) {
  std::vector<Stroke> out;
  // Samples to draw: where the borders' chords stray more than a quarter pixel from them,
  // and those at region edges.
  const auto &L = t.leftBorder(), &R = t.rightBorder();
  const auto& S = t.samples();
  std::vector<char> edge(L.size(), 0);
  for (std::size_t i = 0; i < L.size(); ++i)
    for (const auto& [name, r] : t.regions())
      for (const double b : {r.from, r.to})
        edge[i] = edge[i] || (S[i].s < b && i + 1 < S.size() && S[i + 1].s >= b) || (i > 0 && S[i - 1].s < b && S[i].s >= b);
  const std::vector<std::size_t> keep = keptVertices({&L, &R}, kChordTolPx * px, edge);
  // Asphalt: a triangle strip between the borders, drawn as triangles.
  std::vector<sim::Vec2> tri;
  for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
    const std::size_t i = keep[k], j = keep[k + 1];
    tri.insert(tri.end(), {L[i], R[i], L[j], R[i], R[j], L[j]});
  }
  out.push_back(stroke(tri, asphaltColour(), 1, kGlTriangles));
  // Regions: a tinted band along their stretch.
  for (const auto& [name, r] : t.regions()) {
    std::vector<sim::Vec2> band;
    for (std::size_t k = 0; k + 1 < keep.size(); ++k) {
      const std::size_t i = keep[k], j = keep[k + 1];
      if (S[i].s < r.from || S[i].s >= r.to) continue;
      band.insert(band.end(), {L[i], R[i], L[j], R[i], R[j], L[j]});
    }
    out.push_back(stroke(band, regionTint(name, name == highlight), 1, kGlTriangles));
  }
  const Rgba border{0.25f, 0.25f, 0.25f, 1}, collision{0.6f, 0.3f, 0.3f, 0.5f};
  std::vector<sim::Vec2> lk, rk;
  for (const std::size_t i : keep) lk.push_back(L[i]), rk.push_back(R[i]);
  out.push_back(stroke(lk, border, 2, kGlLineStrip));
  out.push_back(stroke(rk, border, 2, kGlLineStrip));
  for (const auto* c : {&t.leftCollision(), &t.rightCollision()}) {
    std::vector<sim::Vec2> ck;
    for (const std::size_t i : keptVertices({c}, kChordTolPx * px, {})) ck.push_back((*c)[i]);
    out.push_back(stroke(ck, collision, 1, kGlLineStrip));
  }
  const Rgba start{0.0f, 0.65f, 0.0f, 1}, finish{0.8f, 0.0f, 0.8f, 1};
  const auto st = t.lineAt(t.startS()), fi = t.lineAt(t.finishS());
  out.push_back(stroke({st.first, st.second}, start, 4, kGlLines));
  out.push_back(stroke({fi.first, fi.second}, finish, 4, kGlLines));
  // The chosen region's course starts and ends at its bounds: its own start and finish, in the
  // same colours, thinner (a region run had no line to start from or to reach).
  if (const sim::Region* r = highlight.empty() ? nullptr : t.region(highlight)) {
    const auto a = t.lineAt(r->from), b = t.lineAt(r->to);
    out.push_back(stroke({a.first, a.second}, start, 3, kGlLines));
    out.push_back(stroke({b.first, b.second}, finish, 3, kGlLines));
  }
  return out;
}

}  // namespace scaffold::ui
