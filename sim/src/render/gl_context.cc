#include "objik/sim/render/gl_context.h"

#include <EGL/egl.h>
#include <EGL/eglext.h>
#include <GL/osmesa.h>
#include <dlfcn.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>

#include "objik/sim/render/render_error.h"

namespace objik::sim {
namespace {

constexpr std::array<const char*, 2> kEglLibraries = {"libEGL.so.1",
                                                      "libEGL.so"};
constexpr std::array<const char*, 3> kOsMesaLibraries = {
    "libOSMesa.so.8", "libOSMesa.so.6", "libOSMesa.so"};
// OSMesa needs a default framebuffer; MuJoCo renders into its own FBO, so a
// tiny one suffices.
constexpr int kOsMesaBufferSize = 16;

// The function's type, taken from its declaration in the header only.
#define OBJIK_FN(name) decltype(&::name) name = nullptr

// Opens the first library of `names` that loads; nullptr otherwise.
template <size_t N>
void* OpenFirst(const std::array<const char*, N>& names, int flags,
                std::string* error) {
  for (const char* name : names) {
    if (void* handle = dlopen(name, flags)) return handle;
  }
  const char* reason = dlerror();
  *error = "cannot load";
  for (size_t i = 0; i < N; ++i) {
    *error += std::string(i == 0 ? " " : i + 1 == N ? " or " : ", ") + names[i];
  }
  *error += std::string(": ") + (reason ? reason : "not found");
  return nullptr;
}

template <typename Fn>
bool Load(void* library, const char* name, Fn* fn) {
  *fn = reinterpret_cast<Fn>(dlsym(library, name));
  return *fn != nullptr;
}

std::string EglErrorName(EGLint code) {
  struct Name {
    EGLint code;
    const char* name;
  };
  static constexpr Name kNames[] = {
      {EGL_NOT_INITIALIZED, "EGL_NOT_INITIALIZED"},
      {EGL_BAD_ACCESS, "EGL_BAD_ACCESS"},
      {EGL_BAD_ALLOC, "EGL_BAD_ALLOC"},
      {EGL_BAD_ATTRIBUTE, "EGL_BAD_ATTRIBUTE"},
      {EGL_BAD_CONFIG, "EGL_BAD_CONFIG"},
      {EGL_BAD_CONTEXT, "EGL_BAD_CONTEXT"},
      {EGL_BAD_DISPLAY, "EGL_BAD_DISPLAY"},
      {EGL_BAD_MATCH, "EGL_BAD_MATCH"},
      {EGL_BAD_PARAMETER, "EGL_BAD_PARAMETER"}};
  for (const Name& n : kNames) {
    if (n.code == code) return n.name;
  }
  std::array<char, 16> hex{};
  std::snprintf(hex.data(), hex.size(), "0x%04x", code);
  return hex.data();
}

// libEGL, opened once per process, and its initialised display.
struct EglApi {
  OBJIK_FN(eglGetProcAddress);
  OBJIK_FN(eglQueryString);
  OBJIK_FN(eglGetDisplay);
  OBJIK_FN(eglInitialize);
  OBJIK_FN(eglChooseConfig);
  OBJIK_FN(eglBindAPI);
  OBJIK_FN(eglCreateContext);
  OBJIK_FN(eglDestroyContext);
  OBJIK_FN(eglMakeCurrent);
  OBJIK_FN(eglGetCurrentContext);
  OBJIK_FN(eglGetError);
  EGLDisplay display = EGL_NO_DISPLAY;
  EGLConfig config = nullptr;

  std::string Fail(const char* call) const {
    return std::string(call) + " failed (" + EglErrorName(eglGetError()) + ")";
  }

  // Loads the library and initialises a surfaceless display; "" or a reason.
  std::string Open() {
    std::string error;
    void* lib = OpenFirst(kEglLibraries, RTLD_NOW | RTLD_LOCAL, &error);
    if (!lib) return error;
    if (!Load(lib, "eglGetProcAddress", &eglGetProcAddress) ||
        !Load(lib, "eglQueryString", &eglQueryString) ||
        !Load(lib, "eglGetDisplay", &eglGetDisplay) ||
        !Load(lib, "eglInitialize", &eglInitialize) ||
        !Load(lib, "eglChooseConfig", &eglChooseConfig) ||
        !Load(lib, "eglBindAPI", &eglBindAPI) ||
        !Load(lib, "eglCreateContext", &eglCreateContext) ||
        !Load(lib, "eglDestroyContext", &eglDestroyContext) ||
        !Load(lib, "eglMakeCurrent", &eglMakeCurrent) ||
        !Load(lib, "eglGetCurrentContext", &eglGetCurrentContext) ||
        !Load(lib, "eglGetError", &eglGetError)) {
      return "libEGL lacks an EGL 1.4 entry point";
    }
    std::string reason = InitDisplay();
    if (!reason.empty()) return reason;
    return ChooseConfig();
  }

  // Surfaceless platform display first, then the default display.
  std::string InitDisplay() {
    const char* client = eglQueryString(EGL_NO_DISPLAY, EGL_EXTENSIONS);
    auto get_platform_display =
        reinterpret_cast<PFNEGLGETPLATFORMDISPLAYEXTPROC>(
            eglGetProcAddress("eglGetPlatformDisplayEXT"));
    std::string reason;
    if (client && std::strstr(client, "EGL_MESA_platform_surfaceless") &&
        get_platform_display) {
      display = get_platform_display(EGL_PLATFORM_SURFACELESS_MESA,
                                     EGL_DEFAULT_DISPLAY, nullptr);
      if (display != EGL_NO_DISPLAY &&
          eglInitialize(display, nullptr, nullptr) == EGL_TRUE) {
        return "";
      }
      reason = "surfaceless display: " + Fail("eglInitialize") + "; ";
    } else {
      reason = "no EGL_MESA_platform_surfaceless; ";
    }
    const char* platform = std::getenv("EGL_PLATFORM");
    reason += std::string("default display (EGL_PLATFORM=") +
              (platform ? platform : "<unset>") + "): ";
    display = eglGetDisplay(EGL_DEFAULT_DISPLAY);
    if (display == EGL_NO_DISPLAY) return reason + Fail("eglGetDisplay");
    if (eglInitialize(display, nullptr, nullptr) == EGL_TRUE) return "";
    display = EGL_NO_DISPLAY;
    return reason + Fail("eglInitialize");
  }

  std::string ChooseConfig() {
    // pbuffer-capable configs first, then any (contexts stay surfaceless)
    for (EGLint surface_type : {EGL_PBUFFER_BIT, 0}) {
      // clang-format off
      const EGLint attribs[] = {
          EGL_RED_SIZE, 8, EGL_GREEN_SIZE, 8, EGL_BLUE_SIZE, 8,
          EGL_ALPHA_SIZE, 8, EGL_DEPTH_SIZE, 24, EGL_STENCIL_SIZE, 8,
          EGL_SURFACE_TYPE, surface_type,
          EGL_RENDERABLE_TYPE, EGL_OPENGL_BIT, EGL_NONE};
      // clang-format on
      EGLint count = 0;
      if (eglChooseConfig(display, attribs, &config, 1, &count) == EGL_TRUE &&
          count > 0) {
        return "";
      }
    }
    return "no RGBA8/depth24 OpenGL config (" + Fail("eglChooseConfig") + ")";
  }
};

class EglContext : public GlContext {
 public:
  EglContext(EglApi* api, EGLContext context) : api_(api), context_(context) {}
  ~EglContext() override {
    if (api_->eglGetCurrentContext() == context_) {
      api_->eglMakeCurrent(api_->display, EGL_NO_SURFACE, EGL_NO_SURFACE,
                           EGL_NO_CONTEXT);
    }
    api_->eglDestroyContext(api_->display, context_);
  }
  void MakeCurrent() override {
    if (api_->eglGetCurrentContext() == context_) return;
    if (api_->eglMakeCurrent(api_->display, EGL_NO_SURFACE, EGL_NO_SURFACE,
                             context_) != EGL_TRUE) {
      throw RenderError("EGL: " + api_->Fail("eglMakeCurrent"));
    }
  }
  GlBackend backend() const override { return GlBackend::kEgl; }
  // Describes the context; false when GL does not answer.
  bool Check() {
    return Describe(reinterpret_cast<const unsigned char* (*)(unsigned int)>(
        api_->eglGetProcAddress("glGetString")));
  }

 private:
  EglApi* api_;
  EGLContext context_;
};

// Creates an EGL context or returns nullptr with `error` set.
std::unique_ptr<GlContext> CreateEgl(std::string* error) {
  static EglApi api;
  static const std::string open_error = api.Open();
  if (!open_error.empty()) {
    *error = open_error;
    return nullptr;
  }
  if (api.eglBindAPI(EGL_OPENGL_API) != EGL_TRUE) {
    *error = api.Fail("eglBindAPI(EGL_OPENGL_API)");
    return nullptr;
  }
  EGLContext context =
      api.eglCreateContext(api.display, api.config, EGL_NO_CONTEXT, nullptr);
  if (context == EGL_NO_CONTEXT) {
    *error = api.Fail("eglCreateContext");
    return nullptr;
  }
  auto egl = std::make_unique<EglContext>(&api, context);
  if (api.eglMakeCurrent(api.display, EGL_NO_SURFACE, EGL_NO_SURFACE,
                         context) != EGL_TRUE) {
    *error = api.Fail("eglMakeCurrent without surface");
    return nullptr;
  }
  if (!egl->Check()) {
    *error = "glGetString returned nothing";
    return nullptr;
  }
  return egl;
}

// libOSMesa, opened once per process.
struct OsMesaApi {
  OBJIK_FN(OSMesaCreateContextExt);
  OBJIK_FN(OSMesaDestroyContext);
  OBJIK_FN(OSMesaMakeCurrent);
  OBJIK_FN(OSMesaGetCurrentContext);
  OBJIK_FN(OSMesaGetProcAddress);

  // Loads the library; "" or a reason.
  std::string Open() {
    // MuJoCo looks for eglGetProcAddress first; if libEGL is linked in, it
    // would load GL functions through EGL and fail under OSMesa
    if (dlsym(RTLD_DEFAULT, "eglGetProcAddress")) {
      return "libEGL is linked into this binary, so MuJoCo would load GL "
             "functions through EGL (link without libEGL to use OSMesa)";
    }
    std::string error;
    void* lib = OpenFirst(kOsMesaLibraries, RTLD_NOW | RTLD_GLOBAL, &error);
    if (!lib) return error;
    if (!Load(lib, "OSMesaCreateContextExt", &OSMesaCreateContextExt) ||
        !Load(lib, "OSMesaDestroyContext", &OSMesaDestroyContext) ||
        !Load(lib, "OSMesaMakeCurrent", &OSMesaMakeCurrent) ||
        !Load(lib, "OSMesaGetCurrentContext", &OSMesaGetCurrentContext) ||
        !Load(lib, "OSMesaGetProcAddress", &OSMesaGetProcAddress)) {
      return "libOSMesa lacks an OSMesa entry point";
    }
    return "";
  }
};

class OsMesaContext : public GlContext {
 public:
  OsMesaContext(OsMesaApi* api, OSMesaContext context)
      : api_(api), context_(context) {}
  ~OsMesaContext() override { api_->OSMesaDestroyContext(context_); }
  void MakeCurrent() override {
    if (api_->OSMesaGetCurrentContext() == context_) return;
    if (!api_->OSMesaMakeCurrent(context_, buffer_.data(), GL_UNSIGNED_BYTE,
                                 kOsMesaBufferSize, kOsMesaBufferSize)) {
      throw RenderError("OSMesa: OSMesaMakeCurrent failed");
    }
  }
  GlBackend backend() const override { return GlBackend::kOsMesa; }
  // Describes the context; false when GL does not answer.
  bool Check() {
    return Describe(reinterpret_cast<const unsigned char* (*)(unsigned int)>(
        api_->OSMesaGetProcAddress("glGetString")));
  }

 private:
  OsMesaApi* api_;
  OSMesaContext context_;
  std::array<unsigned char, 4 * kOsMesaBufferSize * kOsMesaBufferSize>
      buffer_{};
};

// Creates an OSMesa context or returns nullptr with `error` set.
std::unique_ptr<GlContext> CreateOsMesa(std::string* error) {
  static OsMesaApi api;
  static const std::string open_error = api.Open();
  if (!open_error.empty()) {
    *error = open_error;
    return nullptr;
  }
  OSMesaContext context =
      api.OSMesaCreateContextExt(OSMESA_RGBA, 24, 8, 0, nullptr);
  if (!context) {
    *error = "OSMesaCreateContextExt failed";
    return nullptr;
  }
  auto osmesa = std::make_unique<OsMesaContext>(&api, context);
  try {
    osmesa->MakeCurrent();
  } catch (const RenderError&) {
    *error = "OSMesaMakeCurrent failed";
    return nullptr;
  }
  if (!osmesa->Check()) {
    *error = "glGetString returned nothing";
    return nullptr;
  }
  return osmesa;
}

std::unique_ptr<GlContext> CreateWith(GlBackend backend, std::string* error) {
  return backend == GlBackend::kEgl ? CreateEgl(error) : CreateOsMesa(error);
}

// The backend forced by $OBJIK_OFFSCREEN_GL, if any. Throws on a bad value.
std::optional<GlBackend> ForcedBackend() {
  const char* value = std::getenv(kGlBackendEnv);
  if (!value || !*value) return std::nullopt;
  if (std::strcmp(value, "egl") == 0) return GlBackend::kEgl;
  if (std::strcmp(value, "osmesa") == 0) return GlBackend::kOsMesa;
  throw RenderError(std::string("$") + kGlBackendEnv + "='" + value +
                    "'; expected 'egl' or 'osmesa'");
}

}  // namespace

const char* GlBackendName(GlBackend backend) {
  return backend == GlBackend::kEgl ? "EGL" : "OSMesa";
}

bool GlContext::Describe(const unsigned char* (*get_string)(unsigned int)) {
  if (!get_string) return false;
  const unsigned char* renderer = get_string(GL_RENDERER);
  const unsigned char* version = get_string(GL_VERSION);
  if (!renderer || !version) return false;
  description_ = std::string(GlBackendName(backend())) + ": " +
                 reinterpret_cast<const char*>(renderer) + ", OpenGL " +
                 reinterpret_cast<const char*>(version);
  return true;
}

std::unique_ptr<GlContext> GlContext::Create() {
  // the first successful backend serves the process from then on
  static std::optional<GlBackend> chosen;
  if (!chosen) {
    if (std::optional<GlBackend> forced = ForcedBackend()) chosen = forced;
  }
  if (chosen) {
    std::string error;
    std::unique_ptr<GlContext> context = CreateWith(*chosen, &error);
    if (!context) {
      throw RenderError(
          std::string("no offscreen OpenGL: ") + GlBackendName(*chosen) + ": " +
          error +
          (ForcedBackend() ? std::string(" (forced by $") + kGlBackendEnv + ")"
                           : std::string()));
    }
    return context;
  }
  std::string egl_error;
  if (std::unique_ptr<GlContext> context = CreateEgl(&egl_error)) {
    chosen = GlBackend::kEgl;
    return context;
  }
  std::string osmesa_error;
  if (std::unique_ptr<GlContext> context = CreateOsMesa(&osmesa_error)) {
    chosen = GlBackend::kOsMesa;
    return context;
  }
  throw RenderError("no offscreen OpenGL: EGL: " + egl_error +
                    "; OSMesa: " + osmesa_error);
}

}  // namespace objik::sim
