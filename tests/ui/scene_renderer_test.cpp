// The world view's colours and drawing, checked with no display: contrast ratios of what must
// stand out (the selected segment, the ghost path) on every region tint and beside every path
// colour, and pictures drawn through OSMesa by the same renderer — the selected segment on
// the left region's tint, the robot's size when the whole track is in view, the fit's margin.
#include "ui/scene_renderer.h"

#include <gtest/gtest.h>

#include <cmath>

#include "ui/osmesa_render.h"

using namespace scaffold;
using ui::Rgba;

namespace {
const sim::Track& paper() {
  static const sim::Track t = sim::Track::load(std::string(SCAFFOLD_SOURCE_DIR) + "/resources/tracks/paper.json");
  return t;
}

// Every colour a path step can have: the support levels (3 kappas) and the selected datasets.
std::vector<Rgba> pathColours() {
  std::vector<Rgba> c;
  for (int level = 0; level <= 3; ++level) c.push_back(ui::supportColour(level, 3));
  for (int j = -1; j < 6; ++j) c.push_back(ui::selectionColour(j, 3));
  return c;
}

// The ground under the path: asphalt, and each region's tint over it.
std::vector<Rgba> grounds() {
  std::vector<Rgba> g{ui::asphaltColour()};
  for (const char* r : {"left", "straight", "right"})
    for (bool hl : {false, true}) g.push_back(ui::composite(ui::regionTint(r, hl), ui::asphaltColour()));
  return g;
}

Rgba pixel(const cv::Mat& bgr, int x, int y) {
  const cv::Vec3b p = bgr.at<cv::Vec3b>(y, x);
  return {p[2] / 255.0f, p[1] / 255.0f, p[0] / 255.0f, 1};
}

// Device pixel of a world point in a view.
std::pair<int, int> toPixel(const ui::ViewTransform& v, double x, double y) {
  return {static_cast<int>(std::lround((x - v.cx) * v.scale + v.width / 2.0)),
          static_cast<int>(std::lround(v.height / 2.0 - (y - v.cy) * v.scale))};
}
}  // namespace

TEST(SceneColours, ContrastRatioIsWcag) {
  EXPECT_NEAR(ui::contrastRatio({0, 0, 0, 1}, {1, 1, 1, 1}), 21.0, 1e-9);
  EXPECT_NEAR(ui::contrastRatio({0.5f, 0.5f, 0.5f, 1}, {0.5f, 0.5f, 0.5f, 1}), 1.0, 1e-9);
  // sRGB 0.5 grey: relative luminance 0.2140 -> (1.05) / (0.2640) against white.
  EXPECT_NEAR(ui::contrastRatio({0.5f, 0.5f, 0.5f, 1}, {1, 1, 1, 1}), 1.05 / (0.21404 + 0.05), 1e-3);
  const Rgba half = ui::composite({1, 0, 0, 0.5f}, {0, 0, 1, 1});
  EXPECT_FLOAT_EQ(half.r, 0.5f);
  EXPECT_FLOAT_EQ(half.b, 0.5f);
}

TEST(SceneColours, SelectionBandStandsOutOnEveryTintAndBesideEveryPathColour) {
  const ui::Outlined band = ui::selectionBand();
  for (const Rgba& g : grounds()) {
    const Rgba edge = ui::composite(band.edge, g);
    EXPECT_GE(ui::contrastRatio(edge, g), 4.5) << g.r << " " << g.g << " " << g.b;
    EXPECT_GE(ui::contrastRatio(ui::composite(band.core, edge), edge), 4.5);
    // The path's dots drawn over the band: each stands out from its dark edge.
    for (const Rgba& c : pathColours()) EXPECT_GE(ui::contrastRatio(c, edge), 3.0) << c.r << " " << c.g << " " << c.b;
  }
  EXPECT_GT(band.edge_px, band.core_px + 4);  // the edge shows on both sides of the core
}

TEST(SceneColours, GhostPathStandsOutOnEveryTintAndOnEveryPathColour) {
  const ui::Outlined ghost = ui::ghostLine();
  for (const Rgba& g : grounds()) {
    const Rgba edge = ui::composite(ghost.edge, g);
    EXPECT_GE(ui::contrastRatio(edge, g), 4.5);
    EXPECT_GE(ui::contrastRatio(ui::composite(ghost.core, edge), edge), 4.5);
  }
  // Crossing the path: its edge or its core stands out from each colour.
  for (const Rgba& c : pathColours())
    EXPECT_GE(std::max(ui::contrastRatio(ui::composite(ghost.edge, c), c), ui::contrastRatio(ghost.core, c)), 3.0);
}

TEST(SceneDrawing, FitLeavesAMarginOnEverySide) {
  for (const auto& [w, h] : {std::pair{400, 280}, std::pair{900, 600}, std::pair{1200, 500}}) {
    const ui::ViewTransform v = ui::ViewTransform::fit(paper(), w, h);
    double x0 = 1e9, y0 = 1e9, x1 = -1e9, y1 = -1e9;
    for (const auto* b : {&paper().leftBorder(), &paper().rightBorder()})
      for (const auto& p : *b) {
        const auto [px, py] = toPixel(v, p.x, p.y);
        x0 = std::min<double>(x0, px), x1 = std::max<double>(x1, px), y0 = std::min<double>(y0, py), y1 = std::max<double>(y1, py);
      }
    EXPECT_GE(x0, ui::kFitMarginPx - 1) << w << "x" << h;
    EXPECT_GE(y0, ui::kFitMarginPx - 1) << w << "x" << h;
    EXPECT_LE(x1, w - ui::kFitMarginPx + 1) << w << "x" << h;
    EXPECT_LE(y1, h - ui::kFitMarginPx + 1) << w << "x" << h;
    // ...and the track fills the view along one side (it is a fit, not a shrink).
    EXPECT_TRUE(x1 - x0 > w - 2 * ui::kFitMarginPx - 4 || y1 - y0 > h - 2 * ui::kFitMarginPx - 4);
  }
}

TEST(SceneDrawing, TheRobotShowsWhenTheWholeTrackIsInView) {
  const int w = 420, h = 300;  // the world view of a 900x600 window
  ui::OffscreenRenderer r(w, h);
  ui::Scene s;
  const ui::ViewTransform v = ui::ViewTransform::fit(paper(), w, h);
  ASSERT_LT(0.3 * v.scale, ui::kMinRobotPx);  // at this zoom the true radius is a few pixels
  // On an empty background, so that only the robot is dark.
  s.robot = sim::Pose{v.cx, v.cy, 0.0};
  s.fov_deg = 1;  // a sliver of a camera fan
  const cv::Mat img = r.render(s, v);
  int dark = 0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) dark += ui::contrastRatio(pixel(img, x, y), ui::viewBackground()) > 4;
  // The disc less the white heading line (3 px wide) across its radius.
  const double area = M_PI * ui::kMinRobotPx * ui::kMinRobotPx - 3 * ui::kMinRobotPx;
  EXPECT_GT(dark, 0.8 * area) << "the robot's disc covers " << dark << " pixels";
}

// While a segment is selected the robot's disc is faint, so that what lies under it (the
// segment's end, its corrected path at a run's end) shows through; without one it is dark.
TEST(SceneDrawing, TheRobotIsFaintWhileASegmentIsSelected) {
  const int w = 200, h = 200;
  ui::OffscreenRenderer r(w, h);
  ui::ViewTransform v;
  v.width = w, v.height = h, v.scale = 100;
  ui::Scene s;
  s.robot = sim::Pose{0.0, 0.0, M_PI / 2};  // heading up: the white heading line is off the probe
  s.fov_deg = 1;
  const auto [x, y] = toPixel(v, 0.15, 0.0);  // inside the 0.3 m disc, right of its centre
  const Rgba dark = pixel(r.render(s, v), x, y);
  EXPECT_GT(ui::contrastRatio(dark, ui::viewBackground()), 8.0f);
  for (int i = 0; i < 30; ++i) s.path.push_back({2.0f + 0.01f * static_cast<float>(i), 2.0f, 0.f, ui::supportColour(0, 3), false});
  s.sel_first = 0, s.sel_last = 29;  // elsewhere in the view
  const Rgba faint = pixel(r.render(s, v), x, y);
  EXPECT_LT(ui::contrastRatio(faint, ui::viewBackground()), 3.0f) << faint.r << "," << faint.g << "," << faint.b;
}

TEST(SceneDrawing, TheSelectedSegmentStandsOutOnTheLeftRegionsTint) {
  // A path along the centreline of the left region (tinted, highlighted as the practised one),
  // its middle third selected.
  const sim::Track& t = paper();
  const sim::Region& left = *t.region("left");
  ui::Scene s;
  s.track = &t;
  s.highlight_region = "left";
  for (const auto& smp : t.samples())
    if (smp.s >= left.from && smp.s <= left.to)
      s.path.push_back({static_cast<float>(smp.p.x), static_cast<float>(smp.p.y), static_cast<float>(smp.heading), ui::supportColour(0, 3), false});
  ASSERT_GT(s.path.size(), 60u);
  const int n = static_cast<int>(s.path.size());
  s.sel_first = n / 3, s.sel_last = 2 * n / 3;
  const int w = 900, h = 600;
  ui::ViewTransform v;
  v.width = w, v.height = h, v.scale = 60;  // the region fills the view
  const auto& mid = s.path[static_cast<std::size_t>(n / 2)];
  v.cx = mid.x, v.cy = mid.y;
  ui::OffscreenRenderer r(w, h);
  const cv::Mat img = r.render(s, v);
  // Beside the path, 6 px to its side: the band's edge inside the selection, the tint outside.
  const auto beside = [&](int i) {
    const auto& p = s.path[static_cast<std::size_t>(i)];
    const double off = 6.0 / v.scale, nx = -std::sin(p.theta), ny = std::cos(p.theta);
    const auto [x, y] = toPixel(v, p.x + off * nx, p.y + off * ny);
    return pixel(img, x, y);
  };
  const auto inside = beside(n / 2);
  for (int i : {n / 6, 5 * n / 6}) {
    const Rgba outside = beside(i);
    EXPECT_GE(ui::contrastRatio(inside, outside), 4.5) << "band " << inside.r << "," << inside.g << "," << inside.b << " tint "
                                                       << outside.r << "," << outside.g << "," << outside.b;
  }
}

// A short selection (30 steps of a slow run, 8 px on screen) is drawn 16 px long about its
// middle, so that it shows beyond the robot's disc at the run's end.
TEST(SceneDrawing, AShortSelectionIsDrawnLongEnoughToSee) {
  ui::Scene s;
  for (int i = 0; i < 60; ++i) s.path.push_back({0.13f / 30 * static_cast<float>(i), 0.f, 0.f, ui::supportColour(0, 3), false});
  s.sel_first = 30, s.sel_last = 59;  // 0.13 m: 7.7 px at 60 px/m
  const int w = 300, h = 200;
  ui::ViewTransform v;
  v.width = w, v.height = h, v.scale = 60;
  const auto& mid = s.path[45];
  v.cx = mid.x, v.cy = mid.y;
  ui::OffscreenRenderer r(w, h);
  const cv::Mat img = r.render(s, v);
  // 5 px each way along the path from the middle step, 3 px to its side: the band's white core,
  // and 6 px to its side its dark edge; without the minimum length only the robot's end of it
  // (3.6 px beyond the middle) had any band at all.
  for (const double along : {-5.0, 5.0}) {
    const auto [x, y] = toPixel(v, mid.x + along / v.scale, mid.y + 3.0 / v.scale);
    const Rgba c = pixel(img, x, y);
    EXPECT_GT(c.r + c.g + c.b, 2.5f) << along << ": " << c.r << "," << c.g << "," << c.b;
    const auto [xe, ye] = toPixel(v, mid.x + along / v.scale, mid.y + 6.0 / v.scale);
    const Rgba e = pixel(img, xe, ye);
    EXPECT_LT(e.r + e.g + e.b, 1.0f) << along << ": the band's dark edge, " << e.r << "," << e.g << "," << e.b;
  }
}

// The band of a selection the playback has not reached (after Home only the first step of the
// path is drawn) comes from the run's poses, not from the drawn path.
TEST(SceneDrawing, TheSelectionShowsWhereThePathIsNotDrawnYet) {
  ui::Scene s;
  s.path.push_back({0.f, 0.f, 0.f, ui::supportColour(0, 3), false});
  s.sel_first = 30, s.sel_last = 59;
  for (int i = 30; i <= 59; ++i) s.sel_poses.push_back({0.05 * i, 0.0, 0.0});
  const int w = 300, h = 200;
  ui::ViewTransform v;
  v.width = w, v.height = h, v.scale = 60;
  v.cx = 2.25, v.cy = 0;
  ui::OffscreenRenderer r(w, h);
  const cv::Mat img = r.render(s, v);
  // Along the selected stretch (1.5–2.95 m), 6 px to its side: the band's dark edge.
  for (const double x : {1.7, 2.25, 2.8}) {
    const auto [px, py] = toPixel(v, x, 6.0 / v.scale);
    const Rgba e = pixel(img, px, py);
    EXPECT_LT(e.r + e.g + e.b, 1.0f) << x << ": " << e.r << "," << e.g << "," << e.b;
  }
}

// A run's feedback leaves a mark: setRunPath gives each item's segment (all of it, however far
// the playback is), drawn as a light blue halo beside the path there and nowhere else.
TEST(SceneDrawing, FeedbackGivenLeavesAHaloOnItsSegment) {
  core::RunRecord run;
  run.kind = core::RunKind::Practice;
  for (int i = 0; i < 90; ++i) {
    core::TraceStep st;
    st.x = 0.05 * i;
    run.trace.push_back(st);
  }
  core::FeedbackRecord f;
  f.item = core::FeedbackItem{30, 59, false, 7, 1};
  run.feedback.push_back(f);
  ui::Scene s;
  ui::setRunPath(s, run, false, 3, 3, 10);  // the playback at step 10: the segment not drawn yet
  ASSERT_EQ(s.given.size(), 1u);
  ASSERT_EQ(s.given[0].size(), 30u);
  EXPECT_DOUBLE_EQ(s.given[0].front().x, 1.5);
  EXPECT_DOUBLE_EQ(s.given[0].back().x, 0.05 * 59);
  ui::setRunPath(s, run, false, 3, 3);
  const int w = 400, h = 200;
  ui::ViewTransform v;
  v.width = w, v.height = h, v.scale = 60;
  v.cx = 2.2, v.cy = 0;
  ui::OffscreenRenderer r(w, h);
  const cv::Mat img = r.render(s, v);
  const ui::Rgba halo = ui::composite(ui::givenHalo(), ui::viewBackground());
  // 5 px beside the path: the halo within the segment (1.5-2.95 m), the background beyond it.
  for (const double x : {1.7, 2.2, 2.8}) {
    const auto [px, py] = toPixel(v, x, 5.0 / v.scale);
    const Rgba c = pixel(img, px, py);
    EXPECT_LT(std::abs(c.r - halo.r) + std::abs(c.g - halo.g) + std::abs(c.b - halo.b), 0.1) << x << ": " << c.r << "," << c.g << "," << c.b;
  }
  for (const double x : {0.8, 3.8}) {
    const auto [px, py] = toPixel(v, x, 5.0 / v.scale);
    const Rgba c = pixel(img, px, py);
    EXPECT_GT(std::abs(c.r - halo.r) + std::abs(c.g - halo.g) + std::abs(c.b - halo.b), 0.5) << x << ": " << c.r << "," << c.g << "," << c.b;
  }
  // The segment selected (as right after Apply): the halo still shows beyond the band's edge.
  s.sel_first = 30, s.sel_last = 59;
  const cv::Mat sel = r.render(s, v);
  const auto [px, py] = toPixel(v, 2.2, 10.0 / v.scale);
  const Rgba c = pixel(sel, px, py);
  EXPECT_LT(std::abs(c.r - halo.r) + std::abs(c.g - halo.g) + std::abs(c.b - halo.b), 0.1) << c.r << "," << c.g << "," << c.b;
  // One step (a correcting key): a disc as wide as the halo about it, 5 px beside the path
  // there; 20 px along the path, nothing. A one-point line had drawn nothing at all.
  run.feedback.assign(1, f);
  run.feedback[0].item = core::FeedbackItem{40, 40, false, 0, 1};
  ui::setRunPath(s, run, false, 3, 3);
  s.sel_first = s.sel_last = -1;
  const cv::Mat one = r.render(s, v);
  const auto [qx, qy] = toPixel(v, 0.05 * 40, 5.0 / v.scale);
  const Rgba d = pixel(one, qx, qy);
  EXPECT_LT(std::abs(d.r - halo.r) + std::abs(d.g - halo.g) + std::abs(d.b - halo.b), 0.1) << d.r << "," << d.g << "," << d.b;
  const auto [fx, fy] = toPixel(v, 0.05 * 40 + 20.0 / v.scale, 5.0 / v.scale);
  const Rgba e = pixel(one, fx, fy);
  EXPECT_GT(std::abs(e.r - halo.r) + std::abs(e.g - halo.g) + std::abs(e.b - halo.b), 0.5) << e.r << "," << e.g << "," << e.b;
}

namespace {
double rgbDistance(Rgba a, Rgba b) { return std::sqrt(std::pow(a.r - b.r, 2) + std::pow(a.g - b.g, 2) + std::pow(a.b - b.b, 2)); }
}  // namespace

TEST(SceneColours, TakeoverStepsStandOutInBothColourings) {
  const ui::Outlined dot = ui::takeoverDot();
  EXPECT_EQ(dot.core.r, ui::takeoverColour().r);
  // Its ring on every ground, and its core on its ring.
  for (const Rgba& g : grounds()) {
    EXPECT_GE(ui::contrastRatio(ui::composite(dot.edge, g), g), 4.5);
    EXPECT_GE(ui::contrastRatio(dot.core, ui::composite(dot.edge, g)), 4.5);
  }
  EXPECT_GT(dot.edge_px, dot.core_px + 2);  // the ring shows round the core
  EXPECT_GT(dot.core_px, 4);                // larger than the path's 4-pixel dots
  // A hue no path colour has (support levels, every dataset of three primitives, teleoperation).
  for (const Rgba& c : pathColours()) EXPECT_GE(rgbDistance(ui::takeoverColour(), c), 0.35) << c.r << " " << c.g << " " << c.b;
  // Which colour a step gets: the take-over's in both colourings, else the colouring's.
  core::TraceStep s;
  s.selected = 2, s.support_level = 1;
  for (bool by_sel : {false, true}) {
    s.mode = core::ActionMode::Intervention;
    EXPECT_EQ(ui::stepColour(s, core::RunKind::Practice, by_sel, 3, 3).g, ui::takeoverColour().g);
    s.mode = core::ActionMode::Robot;
    const Rgba want = by_sel ? ui::selectionColour(2, 3) : ui::supportColour(1, 3);
    EXPECT_EQ(ui::stepColour(s, core::RunKind::Practice, by_sel, 3, 3).g, want.g);
    s.mode = core::ActionMode::Teleop;
    EXPECT_FLOAT_EQ(ui::stepColour(s, core::RunKind::Demo, by_sel, 3, 3).b, 0.35f);
  }
}

// The chosen course's region is told apart from the other regions at a glance: its tint over
// the asphalt is at least 0.2 (RGB distance, channels in 0..1) away from the same region's
// plain tint. At an alpha of 0.35 it was 0.14 to 0.16, and a newcomer could not see which
// region was chosen; at 0.5 it is 0.24 to 0.27.
TEST(SceneColours, TheChosenRegionStandsOutFromTheOthers) {
  for (const char* r : {"left", "straight", "right"}) {
    const Rgba chosen = ui::composite(ui::regionTint(r, true), ui::asphaltColour());
    const Rgba plain = ui::composite(ui::regionTint(r, false), ui::asphaltColour());
    EXPECT_GE(rgbDistance(chosen, plain), 0.2) << r << ": " << rgbDistance(chosen, plain);
  }
}

TEST(SceneDrawing, TakeoverStepsAreRingedDotsOnThePath) {
  // A practice run along the straight region's centreline whose middle third a person drove.
  const sim::Track& t = paper();
  const sim::Region& straight = *t.region("straight");
  core::RunRecord run;
  run.kind = core::RunKind::Practice;
  run.course = core::CourseId::region("straight");
  for (const auto& smp : t.samples())
    if (smp.s >= straight.from && smp.s <= straight.to) {
      core::TraceStep st;
      st.x = smp.p.x, st.y = smp.p.y, st.theta = smp.heading;
      run.trace.push_back(st);
    }
  const int n = static_cast<int>(run.trace.size());
  ASSERT_GT(n, 60);
  for (int i = n / 3; i <= 2 * n / 3; ++i) run.trace[static_cast<std::size_t>(i)].mode = core::ActionMode::Intervention;
  ui::Scene s;
  s.track = &t;
  s.heading_ticks = false;
  ui::setRunPath(s, run, false, 3, 3);
  s.robot.reset();
  ASSERT_EQ(static_cast<int>(s.path.size()), n);
  EXPECT_FALSE(s.path[static_cast<std::size_t>(n / 3 - 1)].takeover);
  EXPECT_TRUE(s.path[static_cast<std::size_t>(n / 2)].takeover);
  const int w = 900, h = 600;
  ui::ViewTransform v;
  v.width = w, v.height = h, v.scale = 60;
  const auto& mid = s.path[static_cast<std::size_t>(n / 2)];
  v.cx = mid.x, v.cy = mid.y;
  ui::OffscreenRenderer r(w, h);
  const cv::Mat img = r.render(s, v);
  const auto at = [&](int i, double side_px) {
    const auto& p = s.path[static_cast<std::size_t>(i)];
    const double off = side_px / v.scale, nx = -std::sin(p.theta), ny = std::cos(p.theta);
    const auto [x, y] = toPixel(v, p.x + off * nx, p.y + off * ny);
    return pixel(img, x, y);
  };
  const Rgba ground = ui::composite(ui::regionTint("straight", true), ui::asphaltColour());
  // On a driven step: the pink core, and 4 px beside it the dark ring.
  EXPECT_LT(rgbDistance(at(n / 2, 0), ui::takeoverColour()), 0.15);
  EXPECT_GE(ui::contrastRatio(at(n / 2, 4), ground), 3.0);
  // On the robot's steps, 4 px beside the path is the ground.
  for (int i : {n / 6, 5 * n / 6}) EXPECT_LT(rgbDistance(at(i, 4), ground), 0.1);
}

TEST(SceneDrawing, DotsCloseEnoughToHideTheirJoiningLineLookAsIfItWereDrawn) {
  // The line joining opaque dots at most 2 px apart is not drawn. Dots a hair from opaque
  // (alpha 1 - 1e-7, the same in 8 bits) have their line drawn: the pictures must agree. (They
  // differ from 3 px apart: not drawing the line there fails this test.)
  const int w = 400, h = 200;
  ui::ViewTransform v;
  v.width = w, v.height = h, v.scale = 50, v.cx = 0.013, v.cy = -0.021;
  for (const double gap_px : {1.3, 1.6, 1.99}) {
    cv::Mat img[2];
    for (int line = 0; line < 2; ++line) {
      ui::Scene s;
      s.heading_ticks = false;
      int k = 0;
      // A wavy path, its colour changing every 7 dots.
      for (double x = -3.5; x <= 3.5; x += gap_px / v.scale, ++k) {
        Rgba c = ui::supportColour((k / 7) % 4, 3);
        if (line) c.a = 1 - 1e-7f;
        s.path.push_back({static_cast<float>(x), static_cast<float>(0.4 * std::sin(2 * x)), 0.0f, c, false});
      }
      ui::OffscreenRenderer r(w, h);
      img[line] = r.render(s, v);
    }
    cv::Mat d;
    cv::absdiff(img[0], img[1], d);
    double worst = 0;
    cv::minMaxLoc(d.reshape(1), nullptr, &worst);
    EXPECT_LE(worst, 1) << "at " << gap_px << " px apart";
  }
}
