#include "ui/osmesa_render.h"

#include <GL/osmesa.h>
#include <dlfcn.h>

#include <opencv2/imgproc.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace scaffold::ui {

namespace {
// libOSMesa is opened when the first offscreen renderer is made, not linked: it brings the
// LLVM of its software rasterizer (about 45 MB resident once loaded), which every command
// that draws nothing would otherwise pay for at start.
struct OsMesa {
  decltype(&OSMesaCreateContextExt) create = nullptr;
  decltype(&OSMesaMakeCurrent) make_current = nullptr;
  decltype(&OSMesaGetProcAddress) get_proc = nullptr;
  decltype(&OSMesaDestroyContext) destroy = nullptr;
  std::string error;
};

const OsMesa& osMesa() {
  static const OsMesa lib = [] {
    OsMesa m;
    void* h = nullptr;
    for (const char* name : {"libOSMesa.so.8", "libOSMesa.so"})
      if ((h = dlopen(name, RTLD_NOW | RTLD_LOCAL))) break;
    if (!h) {
      const char* e = dlerror();
      m.error = std::string("OSMesa: cannot load libOSMesa.so.8 (") + (e ? e : "not found") + ")";
      return m;
    }
    m.create = reinterpret_cast<decltype(m.create)>(dlsym(h, "OSMesaCreateContextExt"));
    m.make_current = reinterpret_cast<decltype(m.make_current)>(dlsym(h, "OSMesaMakeCurrent"));
    m.get_proc = reinterpret_cast<decltype(m.get_proc)>(dlsym(h, "OSMesaGetProcAddress"));
    m.destroy = reinterpret_cast<decltype(m.destroy)>(dlsym(h, "OSMesaDestroyContext"));
    if (!m.create || !m.make_current || !m.get_proc || !m.destroy) m.error = "OSMesa: libOSMesa.so.8 lacks an entry point";
    return m;
  }();
  return lib;
}
}  // namespace

struct OffscreenRenderer::Impl {
  OSMesaContext ctx = nullptr;
  std::vector<unsigned char> buffer;
  SceneRenderer renderer;
  void (*finish)() = nullptr;
};

OffscreenRenderer::OffscreenRenderer(int width, int height) : impl_(std::make_unique<Impl>()), w_(width), h_(height) {
  if (width < 1 || height < 1 || width > 8192 || height > 8192)
    throw std::runtime_error("image size must be between 1x1 and 8192x8192");
  const OsMesa& os = osMesa();
  if (!os.error.empty()) throw std::runtime_error(os.error);
  impl_->ctx = os.create(OSMESA_RGBA, 0, 0, 0, nullptr);
  if (!impl_->ctx) throw std::runtime_error("OSMesa: cannot create a context");
  impl_->buffer.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4, 0);
  if (!os.make_current(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, width, height))
    throw std::runtime_error("OSMesa: cannot make the context current");
  // Resolve through OSMesa itself: in a binary that also links libGL, plain gl* symbols would
  // bind to libGL and draw nothing into this buffer.
  if (!impl_->renderer.init([](const char* name) { return reinterpret_cast<void*>(osMesa().get_proc(name)); }))
    throw std::runtime_error("OSMesa: " + impl_->renderer.error());
  impl_->finish = reinterpret_cast<void (*)()>(os.get_proc("glFinish"));
}

OffscreenRenderer::~OffscreenRenderer() {
  if (impl_ && impl_->ctx) {
    osMesa().make_current(nullptr, nullptr, 0, 0, 0);  // unbind first, so Mesa frees the framebuffer
    osMesa().destroy(impl_->ctx);
  }
}

void OffscreenRenderer::draw(const Scene& s, const ViewTransform& v) {
  osMesa().make_current(impl_->ctx, impl_->buffer.data(), GL_UNSIGNED_BYTE, w_, h_);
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
