#pragma once
// An OpenGL context with no window, for rendering MuJoCo scenes offscreen on a headless machine: EGL on Mesa's
// surfaceless platform (llvmpipe renders on the CPU; a GPU driver is used where Mesa has one).
//
// MuJoCo (mjr_makeContext) takes its GL function pointers from the GL library already loaded in the process and
// never loads one itself; this file is why libEGL is loaded. Rendering and OSMesa are not mixed: with libEGL
// loaded MuJoCo picks EGL (shared/reference/rendering.md).
#include <string>

namespace etank::render {

class OffscreenGlContext {
 public:
  // Creates the context and makes it current on the calling thread. Throws UserError naming what failed and how
  // to get OpenGL (Mesa's EGL and llvmpipe) when no EGL display, config or context is available.
  OffscreenGlContext();
  ~OffscreenGlContext();
  OffscreenGlContext(const OffscreenGlContext&) = delete;
  OffscreenGlContext& operator=(const OffscreenGlContext&) = delete;

  void make_current() const;   // throws UserError if EGL refuses
  std::string renderer() const;  // GL_RENDERER, e.g. "llvmpipe (LLVM 15.0.6, 256 bits)"

 private:
  void* display_ = nullptr;  // EGLDisplay
  void* context_ = nullptr;  // EGLContext
};

}  // namespace etank::render
