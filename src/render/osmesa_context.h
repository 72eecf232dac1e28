// An off-screen OpenGL context from OSMesa (software rendering, no display, no GPU).
#pragma once

#include <cstdint>
#include <vector>

namespace jist {

/// Owns one OSMesa context and the RGBA buffer it draws into. Creating one is the only place
/// the renderer touches OpenGL, so code that never constructs a context pays nothing.
///
/// An OpenGL context is current on one thread at a time: call MakeCurrent() on the thread
/// that renders, and do not use one context from two threads at once. Separate contexts may
/// live on separate threads.
class OsmesaContext {
 public:
  /// Creates an RGBA context with a 24-bit depth and 8-bit stencil buffer and a width x height
  /// window buffer, and makes it current on the calling thread. Throws std::runtime_error
  /// with OSMesa's situation when the context cannot be created or made current, or when the
  /// OpenGL version is below 1.5 (MuJoCo's requirement).
  OsmesaContext(int width, int height);
  ~OsmesaContext();
  OsmesaContext(const OsmesaContext&) = delete;
  OsmesaContext& operator=(const OsmesaContext&) = delete;

  /// Binds this context to the calling thread. Throws std::runtime_error on failure.
  void MakeCurrent();

  /// The OpenGL version and renderer strings, e.g. "4.5 (Compatibility Profile) Mesa 22.3.6".
  const char* gl_version() const;
  const char* gl_renderer() const;

 private:
  void* context_ = nullptr;  // OSMesaContext, kept opaque to spare includers <GL/osmesa.h>
  int width_, height_;
  std::vector<uint8_t> buffer_;  // (4 * width * height) RGBA, the window buffer
};

}  // namespace jist
