#include "render/gl_context.hpp"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <fmt/format.h>

#include <cstring>
#include <string_view>

#include "io/error.hpp"

namespace etank::render {
namespace {

constexpr std::string_view kFix =
    "install Mesa's EGL and its software rasteriser (apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri, "
    "or run scripts/setup)";

[[noreturn]] void fail(std::string_view what) {
  throw UserError(fmt::format("no OpenGL for offscreen rendering: {} (EGL error 0x{:04x}); {}", what,
                              static_cast<unsigned>(eglGetError()), kFix));
}

bool has_extension(const char* extensions, std::string_view name) {
  if (extensions == nullptr) return false;
  for (std::string_view rest(extensions); !rest.empty();) {
    const std::size_t end = rest.find(' ');
    if (rest.substr(0, end) == name) return true;
    if (end == std::string_view::npos) break;
    rest.remove_prefix(end + 1);
  }
  return false;
}

// Mesa's surfaceless platform needs no X server or device node; without the extension (another EGL vendor),
// the default display is the best guess.
EGLDisplay headless_display() {
  const char* client_extensions = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (has_extension(client_extensions, "EGL_MESA_platform_surfaceless")) {
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(eglGetProcAddress("eglGetPlatformDisplayEXT"));
    if (get_platform_display != nullptr) {
      EGLDisplay display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
      if (display != EGL_NO_DISPLAY) return display;
    }
  }
  return eglGetDisplay(EGL_DEFAULT_DISPLAY);
}

}  // namespace

OffscreenGlContext::OffscreenGlContext() {
  EGLDisplay display = headless_display();
  if (display == EGL_NO_DISPLAY) fail("no EGL display");
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) fail("eglInitialize failed");
  // Mesa offers no config without a surface type; MuJoCo renders into its own framebuffer objects, so the
  // pbuffer is never drawn to.
  const EGLint config_attributes[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT,
                                      EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8, EGL_ALPHA_SIZE, 8,
                                      EGL_DEPTH_SIZE, 24, EGL_NONE};
  EGLConfig config = nullptr;
  EGLint config_count = 0;
  if (eglChooseConfig(display, config_attributes, &config, 1, &config_count) != EGL_TRUE || config_count < 1)
    fail("no EGL config for desktop OpenGL");
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) fail("desktop OpenGL is not available through EGL");
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) fail("eglCreateContext failed");
  display_ = display;
  context_ = context;
  make_current();
}

// The display is left initialised: EGL displays are shared by the whole process, so terminating it here would
// pull it from under another context.
OffscreenGlContext::~OffscreenGlContext() {
  auto display = static_cast<EGLDisplay>(display_);
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_))
    eglMakeCurrent(display, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  eglDestroyContext(display, static_cast<EGLContext>(context_));
}

void OffscreenGlContext::make_current() const {
  if (eglGetCurrentContext() == static_cast<EGLContext>(context_)) return;
  if (eglMakeCurrent(static_cast<EGLDisplay>(display_), EGL_NO_SURFACE, EGL_NO_SURFACE,
                     static_cast<EGLContext>(context_)) != EGL_TRUE)
    fail("eglMakeCurrent failed (no surfaceless contexts)");
}

std::string OffscreenGlContext::renderer() const {
  make_current();
  using GetString = const unsigned char* (*)(unsigned int);
  auto get_string = reinterpret_cast<GetString>(eglGetProcAddress("glGetString"));
  constexpr unsigned int kGlRenderer = 0x1F01;
  const unsigned char* text = get_string != nullptr ? get_string(kGlRenderer) : nullptr;
  return text != nullptr ? std::string(reinterpret_cast<const char*>(text)) : std::string("unknown");
}

}  // namespace etank::render
