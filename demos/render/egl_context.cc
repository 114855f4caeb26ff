#include "egl_context.h"

#include <GL/glcorearb.h>

#include <cstdio>
#include <cstring>
#include <string_view>
#include <vector>

namespace reach::render_detail {
namespace {

constexpr const char* kInstallHint =
    "headless rendering needs EGL with an OpenGL 3.3 core driver; on Debian/Ubuntu: "
    "apt-get install libegl1 libegl-mesa0 libgl1-mesa-dri (Mesa's llvmpipe needs no GPU "
    "and no display), and libegl-dev libopengl-dev to build";

bool HasExtension(const char* list, std::string_view name) {
  if (list == nullptr) return false;
  std::string_view all(list);
  size_t pos = 0;
  while ((pos = all.find(name, pos)) != std::string_view::npos) {
    const size_t end = pos + name.size();
    if ((pos == 0 || all[pos - 1] == ' ') && (end == all.size() || all[end] == ' ')) return true;
    pos = end;
  }
  return false;
}

std::string EglErrorName(EGLint error) {
  switch (error) {
    case EGL_SUCCESS: return "EGL_SUCCESS";
    case EGL_NOT_INITIALIZED: return "EGL_NOT_INITIALIZED";
    case EGL_BAD_ACCESS: return "EGL_BAD_ACCESS";
    case EGL_BAD_ALLOC: return "EGL_BAD_ALLOC";
    case EGL_BAD_ATTRIBUTE: return "EGL_BAD_ATTRIBUTE";
    case EGL_BAD_CONFIG: return "EGL_BAD_CONFIG";
    case EGL_BAD_CONTEXT: return "EGL_BAD_CONTEXT";
    case EGL_BAD_DISPLAY: return "EGL_BAD_DISPLAY";
    case EGL_BAD_MATCH: return "EGL_BAD_MATCH";
    case EGL_BAD_PARAMETER: return "EGL_BAD_PARAMETER";
    case EGL_BAD_SURFACE: return "EGL_BAD_SURFACE";
    default: {
      char buffer[32];
      std::snprintf(buffer, sizeof(buffer), "EGL error 0x%x", static_cast<unsigned>(error));
      return buffer;
    }
  }
}

bool IsSoftwareRenderer(const char* renderer) {
  if (renderer == nullptr) return false;
  return std::strstr(renderer, "llvmpipe") != nullptr || std::strstr(renderer, "softpipe") != nullptr ||
         std::strstr(renderer, "swrast") != nullptr || std::strstr(renderer, "Software") != nullptr;
}

struct Candidate {
  EGLDisplay display;
  std::string platform;
};

}  // namespace

EglContext::EglContext(RenderDevice device) {
  const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
  if (client == nullptr) {
    eglGetError();
    throw RenderError(std::string("EGL has no client extensions (EGL_EXT_client_extensions), so it "
                                  "cannot run without a display; ") + kInstallHint);
  }
  auto get_platform_display = reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
      eglGetProcAddress("eglGetPlatformDisplayEXT"));
  if (get_platform_display == nullptr || !HasExtension(client, "EGL_EXT_platform_base")) {
    throw RenderError(std::string("EGL lacks EGL_EXT_platform_base (eglGetPlatformDisplayEXT); ") +
                      kInstallHint);
  }

  // Devices split into GPUs (a DRM node, or any non-Mesa-software device)
  // and software ones.
  std::vector<Candidate> gpus, software_devices;
  std::string log;
  if (HasExtension(client, "EGL_EXT_device_enumeration") &&
      HasExtension(client, "EGL_EXT_platform_device")) {
    auto query_devices =
        reinterpret_cast<PFNEGLQUERYDEVICESEXTPROC>(eglGetProcAddress("eglQueryDevicesEXT"));
    auto query_device_string = reinterpret_cast<PFNEGLQUERYDEVICESTRINGEXTPROC>(
        eglGetProcAddress("eglQueryDeviceStringEXT"));
    EGLDeviceEXT devices[16];
    EGLint count = 0;
    if (query_devices != nullptr && query_device_string != nullptr &&
        query_devices(16, devices, &count) == EGL_TRUE) {
      for (EGLint i = 0; i < count; ++i) {
        const char* extensions = query_device_string(devices[i], EGL_EXTENSIONS);
        const char* drm_file = nullptr;
        if (HasExtension(extensions, "EGL_EXT_device_drm")) {
          drm_file = query_device_string(devices[i], EGL_DRM_DEVICE_FILE_EXT);
        }
        eglGetError();  // a device without a DRM file sets an error; not ours to report
        const bool software = HasExtension(extensions, "EGL_MESA_device_software");
        EGLDisplay display = get_platform_display(EGL_PLATFORM_DEVICE_EXT, devices[i], nullptr);
        if (display == EGL_NO_DISPLAY) continue;
        if (software) {
          software_devices.push_back({display, "device (software)"});
        } else {
          gpus.push_back({display, std::string("device (") + (drm_file ? drm_file : "GPU") + ")"});
        }
      }
      if (count == 0) log += "\n  device platform: no EGL devices";
    } else {
      log += "\n  device platform: eglQueryDevicesEXT failed";
    }
  } else {
    log += "\n  device platform: EGL_EXT_device_enumeration/EGL_EXT_platform_device missing";
  }
  std::vector<Candidate> surfaceless;
  if (HasExtension(client, "EGL_MESA_platform_surfaceless")) {
    EGLDisplay display =
        get_platform_display(EGL_PLATFORM_SURFACELESS_MESA, EGL_DEFAULT_DISPLAY, nullptr);
    if (display != EGL_NO_DISPLAY) surfaceless.push_back({display, "surfaceless"});
  } else {
    log += "\n  surfaceless: EGL_MESA_platform_surfaceless missing (not Mesa's EGL)";
  }

  std::vector<Candidate> order;
  auto append = [&order](const std::vector<Candidate>& list) {
    order.insert(order.end(), list.begin(), list.end());
  };
  switch (device) {
    case RenderDevice::kAuto: append(gpus); append(surfaceless); append(software_devices); break;
    case RenderDevice::kGpu: append(gpus); break;
    case RenderDevice::kSoftware: append(software_devices); append(surfaceless); break;
  }
  for (const Candidate& candidate : order) {
    std::string why;
    if (TryDisplay(candidate.display, candidate.platform, &why)) {
      if (device == RenderDevice::kSoftware || device == RenderDevice::kGpu) {
        auto get_string =
            reinterpret_cast<PFNGLGETSTRINGPROC>(eglGetProcAddress("glGetString"));
        const char* renderer =
            get_string ? reinterpret_cast<const char*>(get_string(GL_RENDERER)) : nullptr;
        if (IsSoftwareRenderer(renderer) != (device == RenderDevice::kSoftware)) {
          log += "\n  " + candidate.platform + ": renderer '" + (renderer ? renderer : "?") +
                 "' is not the requested kind";
          eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
          if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
          eglDestroyContext(display_, context_);
          display_ = EGL_NO_DISPLAY;
          context_ = EGL_NO_CONTEXT;
          surface_ = EGL_NO_SURFACE;
          continue;
        }
      }
      return;
    }
    log += "\n  " + candidate.platform + ": " + why;
  }
  if (device == RenderDevice::kGpu && gpus.empty()) log += "\n  no GPU EGL device";
  throw RenderError("no EGL display gives an OpenGL 3.3 core context; tried:" + log + "\n" +
                    kInstallHint);
}

bool EglContext::TryDisplay(EGLDisplay display, const std::string& platform, std::string* why) {
  EGLint major = 0, minor = 0;
  if (eglInitialize(display, &major, &minor) != EGL_TRUE) {
    *why = "eglInitialize failed (" + EglErrorName(eglGetError()) + ")";
    return false;
  }
  // Displays are never terminated: EGL hands every caller of the same
  // platform the same display, so terminating one would pull it from under
  // other renderers in this process.
  if (eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    *why = "desktop OpenGL not supported (eglBindAPI: " + EglErrorName(eglGetError()) + ")";
    return false;
  }
  const char* extensions = eglQueryString(display, EGL_EXTENSIONS);
  const bool surfaceless_context = HasExtension(extensions, "EGL_KHR_surfaceless_context");
  const bool no_config = HasExtension(extensions, "EGL_KHR_no_config_context") ||
                         HasExtension(extensions, "EGL_MESA_configless_context");
  if (major == 1 && minor < 5 && !HasExtension(extensions, "EGL_KHR_create_context")) {
    *why = "EGL " + std::to_string(major) + "." + std::to_string(minor) +
           " without EGL_KHR_create_context cannot ask for a core profile";
    return false;
  }

  EGLConfig config = nullptr;
  EGLint config_count = 0;
  const EGLint pbuffer_attribs[] = {EGL_SURFACE_TYPE, EGL_PBUFFER_BIT, EGL_RENDERABLE_TYPE,
                                    EGL_OPENGL_BIT, EGL_NONE};
  const EGLint any_attribs[] = {EGL_SURFACE_TYPE, EGL_DONT_CARE, EGL_RENDERABLE_TYPE,
                                EGL_OPENGL_BIT, EGL_NONE};
  bool have_pbuffer_config = false;
  if (eglChooseConfig(display, pbuffer_attribs, &config, 1, &config_count) == EGL_TRUE &&
      config_count > 0) {
    have_pbuffer_config = true;
  } else if (eglChooseConfig(display, any_attribs, &config, 1, &config_count) != EGL_TRUE ||
             config_count == 0) {
    eglGetError();
    if (!no_config || !surfaceless_context) {
      *why = "no EGL config renders desktop OpenGL";
      return false;
    }
    config = EGL_NO_CONFIG_KHR;
  }

  const EGLint context_attribs[] = {EGL_CONTEXT_MAJOR_VERSION, 3, EGL_CONTEXT_MINOR_VERSION, 3,
                                    EGL_CONTEXT_OPENGL_PROFILE_MASK,
                                    EGL_CONTEXT_OPENGL_CORE_PROFILE_BIT, EGL_NONE};
  EGLContext context = eglCreateContext(display, config, EGL_NO_CONTEXT, context_attribs);
  if (context == EGL_NO_CONTEXT) {
    *why = "no OpenGL 3.3 core context (eglCreateContext: " + EglErrorName(eglGetError()) + ")";
    return false;
  }
  EGLSurface surface = EGL_NO_SURFACE;
  if (!surfaceless_context) {
    if (!have_pbuffer_config) {
      eglDestroyContext(display, context);
      *why = "neither EGL_KHR_surfaceless_context nor a pbuffer config";
      return false;
    }
    const EGLint surface_attribs[] = {EGL_WIDTH, 1, EGL_HEIGHT, 1, EGL_NONE};
    surface = eglCreatePbufferSurface(display, config, surface_attribs);
    if (surface == EGL_NO_SURFACE) {
      eglDestroyContext(display, context);
      *why = "eglCreatePbufferSurface failed (" + EglErrorName(eglGetError()) + ")";
      return false;
    }
  }
  if (eglMakeCurrent(display, surface, surface, context) != EGL_TRUE) {
    *why = "eglMakeCurrent failed (" + EglErrorName(eglGetError()) + ")";
    if (surface != EGL_NO_SURFACE) eglDestroySurface(display, surface);
    eglDestroyContext(display, context);
    return false;
  }
  display_ = display;
  context_ = context;
  surface_ = surface;
  platform_ = platform;
  return true;
}

EglContext::~EglContext() {
  if (context_ == EGL_NO_CONTEXT) return;
  if (eglQueryAPI() != EGL_OPENGL_API) eglBindAPI(EGL_OPENGL_API);
  if (eglGetCurrentContext() == context_) {
    eglMakeCurrent(display_, EGL_NO_SURFACE, EGL_NO_SURFACE, EGL_NO_CONTEXT);
  }
  if (surface_ != EGL_NO_SURFACE) eglDestroySurface(display_, surface_);
  eglDestroyContext(display_, context_);
}

void EglContext::MakeCurrent() const {
  // The bound API is per thread, and eglGetCurrentContext answers for it.
  if (eglQueryAPI() != EGL_OPENGL_API) eglBindAPI(EGL_OPENGL_API);
  if (eglGetCurrentContext() == context_) return;
  if (eglMakeCurrent(display_, surface_, surface_, context_) != EGL_TRUE) {
    throw RenderError("eglMakeCurrent failed (" + EglErrorName(eglGetError()) +
                      "): is this renderer current on another thread?");
  }
}

}  // namespace reach::render_detail
