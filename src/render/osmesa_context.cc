#include "render/osmesa_context.h"

#include <cstdio>
#include <stdexcept>

#include <GL/osmesa.h>

#include "common/check.h"

namespace jist {

OsmesaContext::OsmesaContext(int width, int height)
    : width_(width), height_(height), buffer_(4 * static_cast<size_t>(width) * height) {
  JIST_DEMAND(width > 0 && height > 0, "context size ", width, "x", height);
  OSMesaContext context = OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 8, nullptr);
  if (context == nullptr) {
    throw std::runtime_error(
        "OSMesa could not create an off-screen OpenGL context (OSMesaCreateContextExt "
        "returned NULL); is libosmesa6 installed and working?");
  }
  context_ = context;
  try {
    MakeCurrent();
    int major = 0, minor = 0;
    const char* version = gl_version();
    if (version == nullptr || std::sscanf(version, "%d.%d", &major, &minor) != 2 ||
        major * 10 + minor < 15) {
      throw std::runtime_error(StrCat("OSMesa provides OpenGL '", version ? version : "?",
                                      "'; MuJoCo needs OpenGL 1.5 or later"));
    }
  } catch (...) {
    OSMesaDestroyContext(context);
    context_ = nullptr;
    throw;
  }
}

OsmesaContext::~OsmesaContext() {
  if (context_ == nullptr) return;
  OSMesaContext context = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() == context) OSMesaMakeCurrent(nullptr, nullptr, GL_UNSIGNED_BYTE, 0, 0);
  OSMesaDestroyContext(context);
}

void OsmesaContext::MakeCurrent() {
  OSMesaContext context = static_cast<OSMesaContext>(context_);
  if (OSMesaGetCurrentContext() == context) return;
  if (!OSMesaMakeCurrent(context, buffer_.data(), GL_UNSIGNED_BYTE, width_, height_)) {
    throw std::runtime_error(StrCat("OSMesaMakeCurrent failed for a ", width_, "x", height_,
                                    " RGBA buffer"));
  }
}

const char* OsmesaContext::gl_version() const {
  return reinterpret_cast<const char*>(glGetString(GL_VERSION));
}

const char* OsmesaContext::gl_renderer() const {
  return reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace jist
