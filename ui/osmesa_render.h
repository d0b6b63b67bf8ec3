// Headless rendering of the world view through OSMesa: no display, no X server, no Qt.
// The same SceneRenderer as the workstation, with GL entry points from OSMesaGetProcAddress.
#pragma once
#include <memory>
#include <opencv2/core.hpp>

#include "ui/scene_renderer.h"

namespace scaffold::ui {

class OffscreenRenderer {
 public:
  // Throws std::runtime_error if OSMesa cannot make a context.
  OffscreenRenderer(int width, int height);
  ~OffscreenRenderer();
  OffscreenRenderer(const OffscreenRenderer&) = delete;
  OffscreenRenderer& operator=(const OffscreenRenderer&) = delete;

  // Draws and returns the frame as 8-bit BGR, top row first.
  cv::Mat render(const Scene& s, const ViewTransform& v);
  // Draws without reading the frame back (for benchmarks); glFinish included.
  void draw(const Scene& s, const ViewTransform& v);
  int width() const { return w_; }
  int height() const { return h_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  int w_, h_;
};

}  // namespace scaffold::ui
