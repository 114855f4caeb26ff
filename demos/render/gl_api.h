// The OpenGL 3.3 core entry points the renderer uses, loaded through
// eglGetProcAddress into a table owned by one context (no globals, no loader
// library). Private to reach::render: GL headers stay in demos/.
#pragma once

#include <GL/glcorearb.h>

#include <string>

namespace reach::gl {

// X(type, name): `name` is loaded as "gl" #name into the member `name`.
#define REACH_GL_FUNCTIONS(X)                                      \
  X(PFNGLGETSTRINGPROC, GetString)                                 \
  X(PFNGLGETINTEGERVPROC, GetIntegerv)                             \
  X(PFNGLGETERRORPROC, GetError)                                   \
  X(PFNGLVIEWPORTPROC, Viewport)                                   \
  X(PFNGLSCISSORPROC, Scissor)                                     \
  X(PFNGLCLEARPROC, Clear)                                         \
  X(PFNGLCLEARCOLORPROC, ClearColor)                               \
  X(PFNGLCLEARDEPTHPROC, ClearDepth)                               \
  X(PFNGLENABLEPROC, Enable)                                       \
  X(PFNGLDISABLEPROC, Disable)                                     \
  X(PFNGLDEPTHFUNCPROC, DepthFunc)                                 \
  X(PFNGLDEPTHMASKPROC, DepthMask)                                 \
  X(PFNGLCOLORMASKPROC, ColorMask)                                 \
  X(PFNGLBLENDFUNCPROC, BlendFunc)                                 \
  X(PFNGLBLENDFUNCSEPARATEPROC, BlendFuncSeparate)                 \
  X(PFNGLCULLFACEPROC, CullFace)                                   \
  X(PFNGLFRONTFACEPROC, FrontFace)                                 \
  X(PFNGLPOLYGONOFFSETPROC, PolygonOffset)                         \
  X(PFNGLREADPIXELSPROC, ReadPixels)                               \
  X(PFNGLPIXELSTOREIPROC, PixelStorei)                             \
  X(PFNGLREADBUFFERPROC, ReadBuffer)                               \
  X(PFNGLDRAWBUFFERPROC, DrawBuffer)                               \
  X(PFNGLFINISHPROC, Finish)                                       \
  X(PFNGLGENFRAMEBUFFERSPROC, GenFramebuffers)                     \
  X(PFNGLDELETEFRAMEBUFFERSPROC, DeleteFramebuffers)               \
  X(PFNGLBINDFRAMEBUFFERPROC, BindFramebuffer)                     \
  X(PFNGLFRAMEBUFFERRENDERBUFFERPROC, FramebufferRenderbuffer)     \
  X(PFNGLFRAMEBUFFERTEXTURE2DPROC, FramebufferTexture2D)           \
  X(PFNGLCHECKFRAMEBUFFERSTATUSPROC, CheckFramebufferStatus)       \
  X(PFNGLBLITFRAMEBUFFERPROC, BlitFramebuffer)                     \
  X(PFNGLGENRENDERBUFFERSPROC, GenRenderbuffers)                   \
  X(PFNGLDELETERENDERBUFFERSPROC, DeleteRenderbuffers)             \
  X(PFNGLBINDRENDERBUFFERPROC, BindRenderbuffer)                   \
  X(PFNGLRENDERBUFFERSTORAGEPROC, RenderbufferStorage)             \
  X(PFNGLRENDERBUFFERSTORAGEMULTISAMPLEPROC, RenderbufferStorageMultisample) \
  X(PFNGLGENTEXTURESPROC, GenTextures)                             \
  X(PFNGLDELETETEXTURESPROC, DeleteTextures)                       \
  X(PFNGLBINDTEXTUREPROC, BindTexture)                             \
  X(PFNGLTEXIMAGE2DPROC, TexImage2D)                               \
  X(PFNGLTEXIMAGE2DMULTISAMPLEPROC, TexImage2DMultisample)         \
  X(PFNGLTEXPARAMETERIPROC, TexParameteri)                         \
  X(PFNGLTEXPARAMETERFVPROC, TexParameterfv)                       \
  X(PFNGLACTIVETEXTUREPROC, ActiveTexture)                         \
  X(PFNGLTEXBUFFERPROC, TexBuffer)                                 \
  X(PFNGLGENBUFFERSPROC, GenBuffers)                               \
  X(PFNGLDELETEBUFFERSPROC, DeleteBuffers)                         \
  X(PFNGLBINDBUFFERPROC, BindBuffer)                               \
  X(PFNGLBUFFERDATAPROC, BufferData)                               \
  X(PFNGLBUFFERSUBDATAPROC, BufferSubData)                         \
  X(PFNGLGENVERTEXARRAYSPROC, GenVertexArrays)                     \
  X(PFNGLDELETEVERTEXARRAYSPROC, DeleteVertexArrays)               \
  X(PFNGLBINDVERTEXARRAYPROC, BindVertexArray)                     \
  X(PFNGLENABLEVERTEXATTRIBARRAYPROC, EnableVertexAttribArray)     \
  X(PFNGLDISABLEVERTEXATTRIBARRAYPROC, DisableVertexAttribArray)   \
  X(PFNGLVERTEXATTRIBPOINTERPROC, VertexAttribPointer)             \
  X(PFNGLVERTEXATTRIBIPOINTERPROC, VertexAttribIPointer)           \
  X(PFNGLVERTEXATTRIBDIVISORPROC, VertexAttribDivisor)             \
  X(PFNGLVERTEXATTRIB3FPROC, VertexAttrib3f)                       \
  X(PFNGLDRAWELEMENTSPROC, DrawElements)                           \
  X(PFNGLDRAWELEMENTSINSTANCEDPROC, DrawElementsInstanced)         \
  X(PFNGLDRAWARRAYSPROC, DrawArrays)                               \
  X(PFNGLCREATESHADERPROC, CreateShader)                           \
  X(PFNGLSHADERSOURCEPROC, ShaderSource)                           \
  X(PFNGLCOMPILESHADERPROC, CompileShader)                         \
  X(PFNGLGETSHADERIVPROC, GetShaderiv)                             \
  X(PFNGLGETSHADERINFOLOGPROC, GetShaderInfoLog)                   \
  X(PFNGLDELETESHADERPROC, DeleteShader)                           \
  X(PFNGLCREATEPROGRAMPROC, CreateProgram)                         \
  X(PFNGLATTACHSHADERPROC, AttachShader)                           \
  X(PFNGLLINKPROGRAMPROC, LinkProgram)                             \
  X(PFNGLGETPROGRAMIVPROC, GetProgramiv)                           \
  X(PFNGLGETPROGRAMINFOLOGPROC, GetProgramInfoLog)                 \
  X(PFNGLDELETEPROGRAMPROC, DeleteProgram)                         \
  X(PFNGLUSEPROGRAMPROC, UseProgram)                               \
  X(PFNGLGETUNIFORMLOCATIONPROC, GetUniformLocation)               \
  X(PFNGLUNIFORM1IPROC, Uniform1i)                                 \
  X(PFNGLUNIFORM1FPROC, Uniform1f)                                 \
  X(PFNGLUNIFORM2FPROC, Uniform2f)                                 \
  X(PFNGLUNIFORM3FPROC, Uniform3f)                                 \
  X(PFNGLUNIFORM4FPROC, Uniform4f)                                 \
  X(PFNGLUNIFORMMATRIX3FVPROC, UniformMatrix3fv)                   \
  X(PFNGLUNIFORMMATRIX4FVPROC, UniformMatrix4fv)

struct Api {
#define REACH_GL_MEMBER(type, name) type name = nullptr;
  REACH_GL_FUNCTIONS(REACH_GL_MEMBER)
#undef REACH_GL_MEMBER
};

// Fills `api` through `get_proc` (eglGetProcAddress). Returns the names of
// the entry points that could not be found, empty on success.
using ProcLoader = void (*(*)(const char*))();
std::string LoadApi(ProcLoader get_proc, Api* api);

// "GL_INVALID_OPERATION", ...
const char* ErrorName(GLenum error);

}  // namespace reach::gl
