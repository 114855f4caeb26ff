#include "gl_api.h"

namespace reach::gl {

std::string LoadApi(ProcLoader get_proc, Api* api) {
  std::string missing;
#define REACH_GL_LOAD(type, name)                                        \
  api->name = reinterpret_cast<type>(get_proc("gl" #name));             \
  if (api->name == nullptr) missing += (missing.empty() ? "gl" : ", gl") + std::string(#name);
  REACH_GL_FUNCTIONS(REACH_GL_LOAD)
#undef REACH_GL_LOAD
  return missing;
}

const char* ErrorName(GLenum error) {
  switch (error) {
    case GL_NO_ERROR: return "GL_NO_ERROR";
    case GL_INVALID_ENUM: return "GL_INVALID_ENUM";
    case GL_INVALID_VALUE: return "GL_INVALID_VALUE";
    case GL_INVALID_OPERATION: return "GL_INVALID_OPERATION";
    case GL_INVALID_FRAMEBUFFER_OPERATION: return "GL_INVALID_FRAMEBUFFER_OPERATION";
    case GL_OUT_OF_MEMORY: return "GL_OUT_OF_MEMORY";
    default: return "unknown GL error";
  }
}

}  // namespace reach::gl
