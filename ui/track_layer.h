// The track as the world view draws it, as GL-free geometry: the asphalt, the region tints,
// the borders, the collision lines, the start and finish lines. It depends only on the track,
// the highlighted region and the size of a pixel, so a renderer that gets the same strokes
// for the same view can reuse the picture it drew of them.
#pragma once
#include <string>
#include <vector>

#include "sim/track.h"

namespace scaffold::ui {

// GL primitive modes used by the strokes (the compatibility profile's values).
constexpr unsigned kGlLines = 0x0001, kGlLineStrip = 0x0003, kGlTriangles = 0x0004;

struct Stroke {
  std::vector<float> xy;  // vertices in metres, x then y
  float r, g, b, a;       // colour
  float width;            // line width in pixels (1 for triangles)
  unsigned mode;          // kGlLines, kGlLineStrip or kGlTriangles
  bool operator==(const Stroke&) const = default;
};

// The strokes of the track, in drawing order, for a view in which one pixel is `px` metres.
std::vector<Stroke> trackStrokes(const sim::Track& t, const std::string& highlight_region, double px);

// The vertices of polylines sampled alike (the two borders: the same index on each) that draw
// them to within `tol` metres: the first, the last, every `forced` one, and between them
// as few as keep each chord within about tol of the vertices it skips.
std::vector<std::size_t> keptVertices(const std::vector<const std::vector<sim::Vec2>*>& lines, double tol,
                                      const std::vector<char>& forced);

// How far, in pixels, a drawn border may be from the track's: its antialiased edge moves by
// less than a quarter of a pixel's shade.
constexpr double kChordTolPx = 0.25;

}  // namespace scaffold::ui
