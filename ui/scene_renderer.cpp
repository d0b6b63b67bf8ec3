#include "ui/scene_renderer.h"

#include "ui/track_layer.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace scaffold::ui {

namespace {
// GL constants (compatibility profile), so that no GL header is needed.
constexpr unsigned kLines = 0x0001, kLineStrip = 0x0003, kTriangleFan = 0x0006, kPoints = 0x0000, kTriangles = 0x0004;
constexpr unsigned kColorBufferBit = 0x00004000, kProjection = 0x1701, kModelview = 0x1700;
constexpr unsigned kVertexArray = 0x8074, kColorArray = 0x8076, kFloat = 0x1406, kBlend = 0x0BE2;
constexpr unsigned kSrcAlpha = 0x0302, kOneMinusSrcAlpha = 0x0303, kLineSmooth = 0x0B20, kPointSmooth = 0x0B10;

// A triangle fan about c (world frame, m): the centre, then 25 points of the arc of `radius`
// from angle `from` to `to` (rad). A disc from 0 to 2 pi; the camera's sector otherwise.
std::vector<sim::Vec2> fan(sim::Vec2 c, double radius, double from, double to) {
  std::vector<sim::Vec2> f{c};
  for (int k = 0; k <= 24; ++k) {
    const double a = from + (to - from) * k / 24;
    f.push_back({c.x + radius * std::cos(a), c.y + radius * std::sin(a)});
  }
  return f;
}
}  // namespace

struct SceneRenderer::Fns {
  void (*Viewport)(int, int, int, int);
  void (*ClearColor)(float, float, float, float);
  void (*Clear)(unsigned);
  void (*MatrixMode)(unsigned);
  void (*LoadIdentity)();
  void (*Ortho)(double, double, double, double, double, double);
  void (*EnableClientState)(unsigned);
  void (*DisableClientState)(unsigned);
  void (*VertexPointer)(int, unsigned, int, const void*);
  void (*ColorPointer)(int, unsigned, int, const void*);
  void (*DrawArrays)(unsigned, int, int);
  void (*LineWidth)(float);
  void (*PointSize)(float);
  void (*Color4f)(float, float, float, float);
  void (*Enable)(unsigned);
  void (*Disable)(unsigned);
  void (*BlendFunc)(unsigned, unsigned);
  void (*ColorMask)(unsigned char, unsigned char, unsigned char, unsigned char);
};

Rgba supportColour(int level, int n_levels) {
  // Green (well supported) through yellow and orange to red (weak).
  static const Rgba c[] = {{0.10f, 0.65f, 0.25f, 1}, {0.75f, 0.80f, 0.10f, 1}, {0.95f, 0.55f, 0.10f, 1}, {0.85f, 0.10f, 0.10f, 1}};
  if (level >= n_levels) return c[3];
  return c[std::min(level, 2)];
}

Rgba selectionColour(int dataset, int n) {
  static const Rgba prim[] = {{0.15f, 0.35f, 0.85f, 1}, {0.10f, 0.60f, 0.20f, 1}, {0.80f, 0.45f, 0.05f, 1}, {0.55f, 0.2f, 0.7f, 1}};
  static const Rgba fb[] = {{0.50f, 0.75f, 1.00f, 1}, {0.55f, 0.90f, 0.45f, 1}, {1.00f, 0.75f, 0.35f, 1}, {0.85f, 0.6f, 1.0f, 1}};
  if (dataset < 0) return {0.4f, 0.4f, 0.4f, 1};
  const bool feedback = dataset >= n;
  const int j = (feedback ? dataset - n : dataset) % 4;
  return feedback ? fb[j] : prim[j];
}

Rgba takeoverColour() { return {0.90f, 0.05f, 0.60f, 1}; }

// A 7-pixel dot in a 10-pixel near-black ring (the path's dots are 4 pixels).
Outlined takeoverDot() { return {{0.05f, 0.02f, 0.08f, 1}, takeoverColour(), 10, 7}; }

Rgba stepColour(const core::TraceStep& s, core::RunKind kind, bool by_sel, int n_primitives, int n_levels) {
  if (kind == core::RunKind::Demo || s.mode == core::ActionMode::Teleop) return {0.3f, 0.3f, 0.35f, 1};
  if (s.mode == core::ActionMode::Intervention) return takeoverColour();
  return by_sel ? selectionColour(s.selected, n_primitives) : supportColour(s.support_level, n_levels);
}

Rgba asphaltColour() { return {0.86f, 0.86f, 0.84f, 1}; }

Rgba regionTint(const std::string& name, bool hl) {
  const float a = hl ? 0.5f : 0.15f;
  return name == "left" ? Rgba{0.3f, 0.5f, 1.0f, a} : name == "right" ? Rgba{1.0f, 0.6f, 0.2f, a} : Rgba{0.3f, 0.8f, 0.3f, a};
}

// An opaque near-black edge: the darkest path colour (blue, luminance 0.13) keeps 3:1 on it.
Outlined selectionBand() { return {{0.03f, 0.03f, 0.08f, 1.0f}, {1.0f, 1.0f, 1.0f, 0.95f}, 16, 8}; }

Rgba viewBackground() { return {0.97f, 0.97f, 0.95f, 1}; }

// A violet, apart from the support colours, the take-over pink, the ghost's cyan and the
// regions' pastel tints (a light blue had vanished on the right turns' tint).
Rgba givenHalo() { return {0.55f, 0.2f, 0.85f, 0.55f}; }

Outlined ghostLine() { return {{0.05f, 0.05f, 0.10f, 0.95f}, {0.0f, 0.90f, 1.0f, 1}, 6, 3}; }

Rgba composite(Rgba o, Rgba u) {
  return {o.r * o.a + u.r * (1 - o.a), o.g * o.a + u.g * (1 - o.a), o.b * o.a + u.b * (1 - o.a), 1};
}

double contrastRatio(Rgba a, Rgba b) {
  const auto lum = [](Rgba c) {
    const auto lin = [](double x) { return x <= 0.03928 ? x / 12.92 : std::pow((x + 0.055) / 1.055, 2.4); };
    return 0.2126 * lin(c.r) + 0.7152 * lin(c.g) + 0.0722 * lin(c.b);
  };
  const double la = lum(a), lb = lum(b);
  return (std::max(la, lb) + 0.05) / (std::min(la, lb) + 0.05);
}

void setRunPath(Scene& sc, const core::RunRecord& r, bool by_sel, int n_primitives, int n_levels, int upto) {
  sc.path.clear();
  const int n = static_cast<int>(r.trace.size());
  const int shown = upto < 0 ? n : std::min(upto + 1, n);
  for (int i = 0; i < shown; ++i) {
    const auto& s = r.trace[static_cast<std::size_t>(i)];
    sc.path.push_back({static_cast<float>(s.x), static_cast<float>(s.y), static_cast<float>(s.theta),
                       stepColour(s, r.kind, by_sel, n_primitives, n_levels),
                       r.kind == core::RunKind::Practice && s.mode == core::ActionMode::Intervention});
  }
  if (shown > 0) {
    const auto& s = r.trace[static_cast<std::size_t>(shown - 1)];
    sc.robot = sim::Pose{s.x, s.y, s.theta};
  } else {
    sc.robot.reset();
  }
  sc.highlight_region = r.course.region();
  sc.given.clear();
  for (const auto& f : r.feedback) {
    std::vector<sim::Vec2> seg;
    for (int i = std::max(0, f.item.first); i <= f.item.last && i < n; ++i)
      seg.push_back({r.trace[static_cast<std::size_t>(i)].x, r.trace[static_cast<std::size_t>(i)].y});
    if (!seg.empty()) sc.given.push_back(std::move(seg));
  }
}

int setSupportMap(Scene& sc, const std::vector<sim::SupportSample>& map, int levels) {
  sc.support_map.clear();
  int weak = 0;
  for (const auto& x : map) {
    sc.support_map.push_back({static_cast<float>(x.pose.x), static_cast<float>(x.pose.y), static_cast<float>(x.pose.theta),
                              supportColour(x.support_level, levels), false});
    weak += x.support_level >= levels;
  }
  return weak;
}

ViewTransform ViewTransform::fit(const sim::Track& t, int width, int height) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  for (const auto* b : {&t.leftBorder(), &t.rightBorder()})
    for (const auto& p : *b) x0 = std::min(x0, p.x), y0 = std::min(y0, p.y), x1 = std::max(x1, p.x), y1 = std::max(y1, p.y);
  ViewTransform v;
  v.width = width, v.height = height;
  v.cx = (x0 + x1) / 2, v.cy = (y0 + y1) / 2;
  // A margin of kFitMarginPx on every side (so the track never touches the docks), or 4 % of
  // a large view.
  const double mx = std::max(kFitMarginPx, 0.04 * width), my = std::max(kFitMarginPx, 0.04 * height);
  v.scale = std::max(1e-3, std::min((width - 2 * mx) / std::max(1e-6, x1 - x0), (height - 2 * my) / std::max(1e-6, y1 - y0)));
  return v;
}

sim::Vec2 ViewTransform::toWorld(double px, double py) const {
  return {cx + (px - width / 2.0) / scale, cy - (py - height / 2.0) / scale};
}

bool SceneRenderer::init(const GetProc& get) {
  auto f = std::make_shared<Fns>();
  bool ok = true;
  auto load = [&](auto& fn, const char* name) {
    fn = reinterpret_cast<std::remove_reference_t<decltype(fn)>>(get(name));
    if (!fn) ok = false, error_ += std::string(error_.empty() ? "missing GL functions: " : ", ") + name;
  };
  load(f->Viewport, "glViewport");
  load(f->ClearColor, "glClearColor");
  load(f->Clear, "glClear");
  load(f->MatrixMode, "glMatrixMode");
  load(f->LoadIdentity, "glLoadIdentity");
  load(f->Ortho, "glOrtho");
  load(f->EnableClientState, "glEnableClientState");
  load(f->DisableClientState, "glDisableClientState");
  load(f->VertexPointer, "glVertexPointer");
  load(f->ColorPointer, "glColorPointer");
  load(f->DrawArrays, "glDrawArrays");
  load(f->LineWidth, "glLineWidth");
  load(f->PointSize, "glPointSize");
  load(f->Color4f, "glColor4f");
  load(f->Enable, "glEnable");
  load(f->Disable, "glDisable");
  load(f->BlendFunc, "glBlendFunc");
  load(f->ColorMask, "glColorMask");
  if (ok) gl_ = f;
  return ok;
}

void SceneRenderer::strip(const std::vector<sim::Vec2>& pts, Rgba c, float width, unsigned mode) {
  if (pts.empty()) return;
  verts_.clear();
  for (const auto& p : pts) verts_.push_back(static_cast<float>(p.x)), verts_.push_back(static_cast<float>(p.y));
  gl_->Color4f(c.r, c.g, c.b, c.a);
  gl_->LineWidth(width);
  gl_->VertexPointer(2, kFloat, 0, verts_.data());
  gl_->DrawArrays(mode, 0, static_cast<int>(pts.size()));
}

void SceneRenderer::draw(const Scene& s, const ViewTransform& v) {
  if (!gl_) return;
  auto& g = *gl_;
  g.Viewport(0, 0, v.width, v.height);
  const Rgba bg = viewBackground();
  g.ClearColor(bg.r, bg.g, bg.b, bg.a);
  g.ColorMask(1, 1, 1, 1);
  g.Clear(kColorBufferBit);
  // Keep the destination opaque: translucent shapes must not make the frame transparent
  // when the host composites it (QOpenGLWidget) or reads it back (OSMesa).
  g.ColorMask(1, 1, 1, 0);
  g.MatrixMode(kProjection);
  g.LoadIdentity();
  const double hw = v.width / (2 * v.scale), hh = v.height / (2 * v.scale);
  g.Ortho(v.cx - hw, v.cx + hw, v.cy - hh, v.cy + hh, -1, 1);
  g.MatrixMode(kModelview);
  g.LoadIdentity();
  g.Enable(kBlend);
  g.BlendFunc(kSrcAlpha, kOneMinusSrcAlpha);
  g.Enable(kLineSmooth);
  g.EnableClientState(kVertexArray);
  const double px = 1.0 / v.scale;  // one pixel in metres
  if (s.track) {
    // Consecutive strokes of one kind and width in one draw call, with a colour per vertex
    // (strips as their segments): GL keeps the primitives' order within a call, so blending
    // is the same, and a software rasterizer pays its cost per call once per group.
    const std::vector<Stroke> strokes = trackStrokes(*s.track, s.highlight_region, px);
    g.EnableClientState(kColorArray);
    for (std::size_t i = 0; i < strokes.size();) {
      const bool tri = strokes[i].mode == kTriangles;
      const float width = strokes[i].width;
      verts_.clear(), cols_.clear();
      for (; i < strokes.size() && (strokes[i].mode == kTriangles) == tri && strokes[i].width == width; ++i) {
        const Stroke& k = strokes[i];
        const std::size_t n = k.xy.size() / 2;
        const auto put = [&](std::size_t j) {
          verts_.push_back(k.xy[2 * j]), verts_.push_back(k.xy[2 * j + 1]);
          cols_.insert(cols_.end(), {k.r, k.g, k.b, k.a});
        };
        if (k.mode == kLineStrip)
          for (std::size_t j = 0; j + 1 < n; ++j) put(j), put(j + 1);
        else
          for (std::size_t j = 0; j < n; ++j) put(j);
      }
      if (verts_.empty()) continue;
      g.LineWidth(width);
      g.ColorPointer(4, kFloat, 0, cols_.data());
      g.VertexPointer(2, kFloat, 0, verts_.data());
      g.DrawArrays(tri ? kTriangles : kLines, 0, static_cast<int>(verts_.size() / 2));
    }
    g.DisableClientState(kColorArray);
  }
  // Support map: a wide translucent band along the centreline, coloured per sample.
  if (!s.support_map.empty()) {
    verts_.clear(), cols_.clear();
    for (const auto& p : s.support_map) {
      verts_.push_back(p.x), verts_.push_back(p.y);
      cols_.insert(cols_.end(), {p.colour.r, p.colour.g, p.colour.b, 0.5f});
    }
    g.EnableClientState(kColorArray);
    g.ColorPointer(4, kFloat, 0, cols_.data());
    g.VertexPointer(2, kFloat, 0, verts_.data());
    // Most of the lane's width on screen, so the path drawn over it stays readable.
    const double lane_px = s.track ? 0.7 * s.track->width() * v.scale : 9.0;
    g.LineWidth(static_cast<float>(std::clamp(lane_px, 3.0, 60.0)));
    g.DrawArrays(kLineStrip, 0, static_cast<int>(s.support_map.size()));
    g.DisableClientState(kColorArray);
  }
  // The robot: its camera's field of view and a disc of its radius, under the selection and
  // the path (which must show where it stands at the end of a run); its heading on top.
  std::vector<sim::Vec2> nose;
  if (s.robot) {
    const sim::Pose& r = *s.robot;
    const double half = s.fov_deg / 2 * std::numbers::pi / 180;
    strip(fan({r.x, r.y}, s.range, r.theta - half, r.theta + half), {1.0f, 0.9f, 0.2f, 0.18f}, 1, kTriangleFan);
    // At least kMinRobotPx in radius, so the robot shows when the whole track is in view.
    const double radius = std::max(s.robot_radius, kMinRobotPx * px);
    // Faint while a segment is selected: at a run's end the disc had hidden the segment's end
    // and its corrected path, the very stretch a person is judging.
    strip(fan({r.x, r.y}, radius, 0, 2 * std::numbers::pi), {0.15f, 0.15f, 0.2f, s.sel_first >= 0 ? 0.35f : 0.9f}, 1, kTriangleFan);
    nose = {{r.x, r.y}, {r.x + 2 * radius * std::cos(r.theta), r.y + 2 * radius * std::sin(r.theta)}};
  }
  for (const auto& seg : s.given) {
    double len = 0;
    for (std::size_t i = 1; i < seg.size(); ++i) len += std::hypot(seg[i].x - seg[i - 1].x, seg[i].y - seg[i - 1].y);
    if (len >= kGivenHaloPx * px) {
      strip(seg, givenHalo(), kGivenHaloPx, kLineStrip);
      continue;
    }
    // Shorter than the halo is wide (one step: a correcting key), a line draws next to
    // nothing: a disc as wide as the halo about its middle step.
    strip(fan(seg[seg.size() / 2], kGivenHaloPx / 2 * px, 0, 2 * std::numbers::pi), givenHalo(), 1, kTriangleFan);
  }
  // Selected segment: a wide dark band with a light core under the path (a single step: a
  // short stretch around it, so that it shows too).
  std::vector<sim::Pose> sel = s.sel_poses;
  if (sel.empty() && s.sel_first >= 0 && s.sel_last >= s.sel_first && s.sel_last < static_cast<int>(s.path.size()))
    for (int i = s.sel_first; i <= s.sel_last; ++i) {
      const PathPoint& q = s.path[static_cast<std::size_t>(i)];
      sel.push_back({q.x, q.y, q.theta});
    }
  if (s.sel_first >= 0 && !sel.empty()) {
    std::vector<sim::Vec2> seg;
    for (const sim::Pose& q : sel) seg.push_back({q.x, q.y});
    // A segment shorter than kMinSelectionPx on screen (one step; or many of a slow run: 30 steps
    // at 0.13 m/s drew as a 3 px tick under the robot's disc) is drawn that long about its middle
    // step, along the heading there.
    double len = 0;
    for (std::size_t i = 1; i < seg.size(); ++i) len += std::hypot(seg[i].x - seg[i - 1].x, seg[i].y - seg[i - 1].y);
    if (len < kMinSelectionPx * px) {
      const sim::Pose& p = sel[(sel.size() - 1) / 2];
      const double h = kMinSelectionPx / 2 * px;
      seg = {{p.x - h * std::cos(p.theta), p.y - h * std::sin(p.theta)}, {p.x + h * std::cos(p.theta), p.y + h * std::sin(p.theta)}};
    }
    const Outlined band = selectionBand();
    strip(seg, band.edge, band.edge_px, kLineStrip);
    strip(seg, band.core, band.core_px, kLineStrip);
  }
  // The path: a point per step, coloured, with heading ticks. At 30 Hz a run has many steps
  // per pixel when the whole track is in view, and each step's 4-pixel dot is painted over by
  // the following ones; so of the steps within 1.5 pixels only the last is drawn (chosen from
  // the end backwards): the picture is the same, the primitive count bounded by the screen.
  if (!s.path.empty()) {
    verts_.clear(), cols_.clear();
    const double m2 = (1.5 * px) * (1.5 * px), tick2 = (6.0 * px) * (6.0 * px);
    std::vector<std::size_t> drawn;
    for (std::size_t i = s.path.size(); i-- > 0;) {
      if (!drawn.empty()) {
        const auto &p = s.path[i], &q = s.path[drawn.back()];
        const double dx = p.x - q.x, dy = p.y - q.y;
        if (i > 0 && dx * dx + dy * dy < m2) continue;
      }
      drawn.push_back(i);
    }
    std::vector<float> tv, tc;
    const float len = 0.12f;
    std::size_t last_tick = 0;
    bool any_tick = false;
    for (auto it = drawn.rbegin(); it != drawn.rend(); ++it) {
      const std::size_t i = *it;
      const auto& p = s.path[i];
      verts_.push_back(p.x), verts_.push_back(p.y);
      cols_.insert(cols_.end(), {p.colour.r, p.colour.g, p.colour.b, p.colour.a});
      // A heading tick on drawn steps, at least 6 pixels apart (every third step when zoomed in).
      const auto& t = s.path[last_tick];
      const double tx = p.x - t.x, ty = p.y - t.y;
      if (s.heading_ticks && (i % 3 == 0 || drawn.size() < s.path.size()) && (!any_tick || tx * tx + ty * ty >= tick2)) {
        any_tick = true, last_tick = i;
        tv.insert(tv.end(), {p.x, p.y, p.x + len * std::cos(p.theta), p.y + len * std::sin(p.theta)});
        for (int k = 0; k < 2; ++k) tc.insert(tc.end(), {p.colour.r, p.colour.g, p.colour.b, 0.8f});
      }
    }
    const int n = static_cast<int>(verts_.size() / 2);
    // The line joining the dots, less the segments that lie inside both of their opaque dots
    // (ends at most 2 px apart: the 1.5 px line then stays over a pixel inside the 4 px dots'
    // antialiased rims), which the dots would paint over.
    std::vector<float> lv, lc;
    const double hidden2 = (2.0 * px) * (2.0 * px);
    for (int k = 0; k + 1 < n; ++k) {
      const float *a = &verts_[2 * static_cast<std::size_t>(k)], *ca = &cols_[4 * static_cast<std::size_t>(k)];
      const double dx = a[2] - a[0], dy = a[3] - a[1];
      if (dx * dx + dy * dy <= hidden2 && ca[3] == 1 && ca[7] == 1) continue;
      lv.insert(lv.end(), a, a + 4);
      lc.insert(lc.end(), ca, ca + 8);
    }
    g.EnableClientState(kColorArray);
    g.LineWidth(1.5f);
    if (!lv.empty()) {
      g.ColorPointer(4, kFloat, 0, lc.data());
      g.VertexPointer(2, kFloat, 0, lv.data());
      g.DrawArrays(kLines, 0, static_cast<int>(lv.size() / 2));
    }
    g.ColorPointer(4, kFloat, 0, cols_.data());
    g.VertexPointer(2, kFloat, 0, verts_.data());
    g.Enable(kPointSmooth);
    g.PointSize(4.0f);
    g.DrawArrays(kPoints, 0, n);
    // Take-over steps: larger ringed dots over the rest of the path.
    std::vector<sim::Vec2> taken;
    for (auto it = drawn.rbegin(); it != drawn.rend(); ++it)
      if (s.path[*it].takeover) taken.push_back({s.path[*it].x, s.path[*it].y});
    if (!taken.empty()) {
      g.DisableClientState(kColorArray);
      const Outlined dot = takeoverDot();
      for (const auto& [c, size] : {std::pair{dot.edge, dot.edge_px}, std::pair{dot.core, dot.core_px}}) {
        g.PointSize(size);
        strip(taken, c, 1, kPoints);
      }
      g.EnableClientState(kColorArray);
    }
    if (!tv.empty()) {
      g.ColorPointer(4, kFloat, 0, tc.data());
      g.VertexPointer(2, kFloat, 0, tv.data());
      g.LineWidth(1.0f);
      g.DrawArrays(kLines, 0, static_cast<int>(tv.size() / 2));
    }
    g.DisableClientState(kColorArray);
  }
  if (!s.ghost.empty()) {
    const Outlined g = ghostLine();
    strip(s.ghost, g.edge, g.edge_px, kLineStrip);
    strip(s.ghost, g.core, g.core_px, kLineStrip);
  }
  if (!nose.empty()) strip(nose, {1, 1, 1, 1}, 3, kLines);
  g.DisableClientState(kVertexArray);
  g.ColorMask(1, 1, 1, 1);
}

}  // namespace scaffold::ui
