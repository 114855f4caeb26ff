// A headless OpenGL 3.3 core context through EGL, with no window system:
// a GPU through the EGL device platform when there is one, else Mesa's
// surfaceless platform (a render node, or llvmpipe without any GPU), else any
// EGL device (Mesa's software device). Private to reach::render.
#pragma once

#include <EGL/egl.h>
#include <EGL/eglext.h>

#include <string>

#include "reach/render/renderer.h"

namespace reach::render_detail {

class EglContext {
 public:
  // Throws RenderError listing what was tried and what to install when no
  // platform gives an OpenGL 3.3 core context.
  explicit EglContext(RenderDevice device);
  ~EglContext();
  EglContext(const EglContext&) = delete;
  EglContext& operator=(const EglContext&) = delete;

  // Makes the context current on the calling thread (cheap when it is).
  // Throws RenderError when EGL refuses.
  void MakeCurrent() const;

  // How the display was obtained: "device (/dev/dri/renderD128)",
  // "surfaceless", "device (software)".
  const std::string& platform() const { return platform_; }

 private:
  bool TryDisplay(EGLDisplay display, const std::string& platform, std::string* why);

  EGLDisplay display_ = EGL_NO_DISPLAY;
  EGLContext context_ = EGL_NO_CONTEXT;
  EGLSurface surface_ = EGL_NO_SURFACE;  // a 1x1 pbuffer without EGL_KHR_surfaceless_context
  std::string platform_;
};

}  // namespace reach::render_detail
