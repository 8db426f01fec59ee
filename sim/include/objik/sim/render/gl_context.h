// An OpenGL context with no window and no display: EGL surfaceless or OSMesa.
#ifndef OBJIK_SIM_RENDER_GL_CONTEXT_H_
#define OBJIK_SIM_RENDER_GL_CONTEXT_H_

#include <memory>
#include <string>

namespace objik::sim {

// The offscreen OpenGL implementation a process renders with.
enum class GlBackend { kEgl, kOsMesa };

// "EGL" or "OSMesa".
const char* GlBackendName(GlBackend backend);

// Environment variable that forces a backend: "egl" or "osmesa".
inline constexpr const char* kGlBackendEnv = "OBJIK_OFFSCREEN_GL";

// One offscreen OpenGL context. Both libraries are opened with dlopen, so the
// binary has no link dependency on libEGL or libOSMesa.
//
// MuJoCo 2.2.2's mjr_makeContext loads GL function pointers itself: it takes
// eglGetProcAddress, then OSMesaGetProcAddress, then glXGetProcAddressARB
// from the global symbol scope, and otherwise asks the first GL library
// loaded into the process. libEGL is therefore opened RTLD_LOCAL (found by
// MuJoCo's library scan) and libOSMesa RTLD_GLOBAL (found first, as long as
// no libEGL is linked into the binary). Because of this, the first context
// fixes the backend for the whole process.
//
// Not thread-safe; use each context from one thread at a time.
class GlContext {
 public:
  // Creates a context with the process's backend. On first use the backend
  // is chosen: $OBJIK_OFFSCREEN_GL if set, otherwise EGL surfaceless
  // (EGL_MESA_platform_surfaceless, else eglGetDisplay(EGL_DEFAULT_DISPLAY),
  // which honours $EGL_PLATFORM), otherwise OSMesa. Leaves the new context
  // current. Throws RenderError "no offscreen OpenGL: EGL: <reason>; OSMesa:
  // <reason>" when neither works.
  static std::unique_ptr<GlContext> Create();

  virtual ~GlContext() = default;
  GlContext(const GlContext&) = delete;
  GlContext& operator=(const GlContext&) = delete;

  // Makes this context current on the calling thread. Throws RenderError.
  virtual void MakeCurrent() = 0;
  // The implementation behind this context.
  virtual GlBackend backend() const = 0;
  // E.g. "EGL: llvmpipe (LLVM 15.0.6, 256 bits), OpenGL 4.5 (Mesa 22.3.6)".
  const std::string& description() const { return description_; }

 protected:
  GlContext() = default;
  // Sets description() from glGetString (GL_RENDERER, GL_VERSION) once the
  // context is current; returns false when glGetString returns nothing.
  bool Describe(const unsigned char* (*get_string)(unsigned int name));

 private:
  std::string description_;
};

}  // namespace objik::sim

#endif  // OBJIK_SIM_RENDER_GL_CONTEXT_H_
