#include "ui/osmesa_render.h"

#include <GL/osmesa.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <vector>

namespace scaffold::ui {

struct OffscreenRenderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  SceneRenderer renderer;
  void (*finish)() = nullptr;
};

OffscreenRenderer::OffscreenRenderer(int width, int height) : impl_(std::make_unique<Impl>()), w_(width), h_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw std::runtime_error("image size must be between 1x1 and 8192x8192");
  impl_->ctx = OSMesaCreateContextExt(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create a context");
  impl_->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa: cannot make the context current");
  // Resolve through OSMesa itself: in a binary that also links libGL, plain gl* symbols would
  // bind to libGL and draw nothing into this buffer.
  if (!impl_->renderer.init([](const char* name) { return reinterpret_cast<void*>(OSMesaGetProcAddress(name)); }))
    throw std::runtime_error("OSMesa: " + impl_->renderer.error());
  impl_->finish = reinterpret_cast<void (*)()>(OSMesaGetProcAddress("glFinish"));
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_ && impl_->ctx) {
    OSMesaMakeCurrent(nullptr, nullptr, 0, 0, 0);  // unbind first, so Mesa frees the framebuffer
    OSMesaDestroyContext(impl_->ctx);
  }
}

void OffscreenRenderer::draw(const Scene& s, const ViewTransform& v) {
  OSMesaMakeCurrent(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, w_, h_);
  ViewTransform vt = v;
  vt.width = w_, vt.height = h_;
  impl_->renderer.draw(s, vt);
  if (impl_->finish) impl_->finish();
}

cv::Mat OffscreenRenderer::render(const Scene& s, const ViewTransform& v) {
  draw(s, v);
  // The buffer is RGBA with the bottom row first.
  cv::Mat rgba(h_, w_, CV_8UC4, impl_->buffer.data());
  cv::Mat bgr;
  cv::cvtColor(rgba, bgr, cv::COLOR_RGBA2BGR);
  cv::flip(bgr, bgr, 0);
  return bgr;
}

}  // namespace scaffold::ui
