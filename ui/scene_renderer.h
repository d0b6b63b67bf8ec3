// The world view's OpenGL renderer, shared by the workstation (QOpenGLWidget) and headless
// rendering (OSMesa). It has no Qt: every GL entry point is resolved through the host
// context's get-proc-address, because in a binary that links both Qt's libGL and OSMesa,
// plain gl* calls would bind to libGL and draw nothing into an OSMesa buffer.
// Uses the compatibility profile (client-side vertex arrays); world units are metres.
#pragma once
#include <array>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "core/history.h"
#include "sim/support_map.h"
#include "sim/track.h"

namespace scaffold::ui {

struct Rgba {
  float r = 0, g = 0, b = 0, a = 1;
};

// An outlined line or dot: a wide edge under a narrower core (widths in pixels).
struct Outlined {
  Rgba edge, core;
  float edge_px, core_px;
};

// Colours of the F3MRP path: by support level (one per kappa threshold, then "weak"), or by
// the selected dataset (primitive j, feedback j + N).
Rgba supportColour(int level, int n_levels);
Rgba selectionColour(int dataset, int n_primitives);
// The steps a person drove after taking over a practice run (ActionMode::Intervention), in
// both colourings: a colour that neither colouring uses (magenta-pink), each dot drawn larger
// and ringed in near-black so that it stands out on every tint and beside every path colour.
Rgba takeoverColour();
Outlined takeoverDot();
// A step's colour on the path: a demonstration's grey, a take-over's takeoverColour(), else
// by support or by the selected dataset.
Rgba stepColour(const core::TraceStep& s, core::RunKind kind, bool by_selection, int n_primitives, int n_levels);

// The ground the path is drawn on: the asphalt, and each region's translucent tint over it
// (the practised region's stronger).
Rgba asphaltColour();
Rgba regionTint(const std::string& region, bool highlighted);
// What must stand out on every tint and beside every path colour: the selected segment is a
// wide dark band with a light core under the path; the ghost path of a correction a cyan
// line with a dark edge over everything.
Outlined selectionBand();
Rgba viewBackground();  // the world view's clear colour, opaque (off the track)
Rgba givenHalo();  // the feedback-given halo's colour, kGivenHaloPx wide
constexpr float kGivenHaloPx = 22;  // wider than the selection band (16 px), so that it shows around a selected segment
Outlined ghostLine();
// Colour `over` (with its alpha) composited over opaque `under`; the WCAG 2 contrast ratio of
// two opaque colours (1 to 21).
Rgba composite(Rgba over, Rgba under);
double contrastRatio(Rgba a, Rgba b);
// The robot's disc is drawn at least this many pixels in radius, so it can be seen when the
// whole track is in view.
constexpr double kMinRobotPx = 7.0;
// A selected segment is drawn at least this long on screen (px), about its middle step.
constexpr double kMinSelectionPx = 16.0;

struct PathPoint {
  float x, y, theta;
  Rgba colour;
  bool takeover;  // a step a person drove after taking over: drawn as takeoverDot()
};

struct Scene {
  const sim::Track* track = nullptr;
  std::vector<PathPoint> path;
  bool heading_ticks = true;
  int sel_first = -1, sel_last = -1;       // highlighted step range, -1: none
  // The highlighted steps' poses from the whole run, so that the band shows where the playback
  // has not drawn the path yet; empty: the band is path[sel_first..sel_last].
  std::vector<sim::Pose> sel_poses;
  std::vector<sim::Vec2> ghost;            // preview path of corrected actions
  // The segments the shown run's feedback was given on (its whole positions, however far the
  // playback is): a halo under the path, so that a correction applied leaves a mark.
  std::vector<std::vector<sim::Vec2>> given;
  std::vector<PathPoint> support_map;      // centreline coloured by support (a wide band)
  std::optional<sim::Pose> robot;
  double robot_radius = 0.3, fov_deg = 130, range = 5.0;
  std::string highlight_region;            // region drawn emphasised (practice course)
};

constexpr double kFitMarginPx = 24.0;

struct ViewTransform {
  double cx = 0, cy = 0;  // world point at the viewport centre
  double scale = 20;      // pixels per metre
  int width = 800, height = 600;
  // Fits the track into the viewport with a margin of at least kFitMarginPx pixels.
  static ViewTransform fit(const sim::Track& t, int width, int height);
  sim::Vec2 toWorld(double px, double py) const;  // py downwards
};

// The F3MRP path of a run (steps 0..upto, all if upto < 0) coloured by support or by the
// selected policy (stepColour), with the robot at its last shown step; teleoperated runs in
// grey, take-over steps marked; its feedback items' segments in Scene::given.
void setRunPath(Scene& s, const core::RunRecord& r, bool by_selection, int n_primitives, int n_levels, int upto = -1);
// The support map drawn as the centreline coloured by support level; returns how many
// samples are weakly supported (beyond the largest kappa).
int setSupportMap(Scene& s, const std::vector<sim::SupportSample>& map, int n_levels);

class SceneRenderer {
 public:
  using GetProc = std::function<void*(const char*)>;
  // Resolves the GL functions; false (with error()) if one is missing.
  bool init(const GetProc& get);
  const std::string& error() const { return error_; }
  void draw(const Scene& s, const ViewTransform& v);

 private:
  struct Fns;
  std::shared_ptr<Fns> gl_;
  std::string error_;
  std::vector<float> verts_, cols_;
  void strip(const std::vector<sim::Vec2>& pts, Rgba c, float width, unsigned mode);
};

}  // namespace scaffold::ui
