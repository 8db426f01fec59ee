// The interactive viewer: a GLFW window with the mouse and keyboard controls
// of MuJoCo's `simulate`.
#include <GLFW/glfw3.h>

#include <cstdlib>
#include <memory>
#include <string>
#include <vector>

#include "objik/sim/errors.h"
#include "objik/sim/render/image_io.h"
#include "objik/sim/render/render_error.h"
#include "objik/sim/render/video.h"
#include "objik/sim/render/viewer.h"
#include "objik/sim/render/viewer_support.h"

namespace objik::sim {
namespace {

constexpr double kDoubleClickSeconds = 0.3;
constexpr double kScrollZoom = 0.05;  // per scroll tick, in window heights
// Wall time per frame the simulation may use; the rest is for rendering.
constexpr double kStepBudget = 0.7 / kViewerFps;  // [s]

std::string& LastGlfwError() {
  static std::string error;
  return error;
}

void OnGlfwError(int, const char* description) {
  LastGlfwError() = description ? description : "unknown GLFW error";
}

// A double-click, handled in the main loop (not inside GLFW callbacks).
struct Click {
  int button = -1;  // GLFW_MOUSE_BUTTON_*, -1: none
  double x = 0, y = 0;
};

// Everything the window and its callbacks share.
class WindowViewer {
 public:
  WindowViewer(Scene& scene, const ViewerOptions& options,
               const ViewerHooks& hooks);
  ~WindowViewer();
  WindowViewer(const WindowViewer&) = delete;
  WindowViewer& operator=(const WindowViewer&) = delete;

  // Opens the window and MuJoCo's context; throws RenderError.
  void Open();
  // The main loop.
  void Run();

 private:
  static WindowViewer* From(GLFWwindow* window) {
    return static_cast<WindowViewer*>(glfwGetWindowUserPointer(window));
  }
  void OnKey(int key, int action, int mods);
  void OnButton(int button, int action, int mods);
  void OnMove(double x, double y);
  void Select(const Click& click);
  void Step();
  void Simulate();
  void RenderFrame(bool capture);

  Scene& scene_;
  const mjModel* m_;
  mjData* d_;
  const ViewerOptions& options_;
  ViewerHooks hooks_;
  GLFWwindow* window_ = nullptr;
  mjvScene scn_;
  mjvCamera cam_;
  mjvOption opt_;
  mjvPerturb pert_;
  mjrContext con_;
  RealTimePacer pacer_;
  Decorations scratch_;
  OverlayInfo overlay_;
  bool paused_;
  bool step_once_ = false;
  bool reset_ = false;
  int released_body_ = 0;  // body whose perturbation force must be cleared
  Click click_;
  double last_press_time_ = -1;
  int last_press_button_ = -1;
  double last_x_ = 0, last_y_ = 0;
  std::vector<uint8_t> rgb_;
  int rgb_width_ = 0, rgb_height_ = 0;
  std::unique_ptr<VideoRecorder> video_;
};

WindowViewer::WindowViewer(Scene& scene, const ViewerOptions& options,
                           const ViewerHooks& hooks)
    : scene_(scene),
      m_(scene.model()),
      d_(scene.data()),
      options_(options),
      hooks_(WithDefaultHooks(scene, hooks)),
      paused_(options.paused) {
  overlay_.interactive = true;
  mjv_defaultScene(&scn_);
  mjv_defaultOption(&opt_);
  mjv_defaultPerturb(&pert_);
  mjr_defaultContext(&con_);
  cam_ = MakeFreeCamera(options.camera);
}

void WindowViewer::Open() {
  const char* display = std::getenv("DISPLAY");
  if (!display || !*display) {
    throw RenderError("cannot open a window: no DISPLAY; use --headless");
  }
  glfwSetErrorCallback(OnGlfwError);
  if (!glfwInit()) {
    throw RenderError(
        "cannot open a window on DISPLAY=" + std::string(display) + ": " +
        LastGlfwError() + "; use --headless");
  }
  glfwWindowHint(GLFW_SAMPLES, 4);
  glfwWindowHint(GLFW_RESIZABLE, options_.record.empty());
  window_ = glfwCreateWindow(options_.width, options_.height,
                             options_.title.c_str(), nullptr, nullptr);
  if (!window_) {
    throw RenderError(
        "cannot open a window on DISPLAY=" + std::string(display) + ": " +
        LastGlfwError() + "; use --headless");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  try {
    mjv_makeScene(m_, &scn_, kSceneMaxGeom);
    if (options_.fast_render) UseFastRendering(&scn_);
    mjr_makeContext(m_, &con_, mjFONTSCALE_150);
  } catch (const MujocoError& e) {
    throw RenderError(std::string("cannot render into the window: MuJoCo: ") +
                      e.what());
  }
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_,
                     [](GLFWwindow* w, int key, int, int action, int mods) {
                       From(w)->OnKey(key, action, mods);
                     });
  glfwSetMouseButtonCallback(
      window_, [](GLFWwindow* w, int button, int action, int mods) {
        From(w)->OnButton(button, action, mods);
      });
  glfwSetCursorPosCallback(window_, [](GLFWwindow* w, double x, double y) {
    From(w)->OnMove(x, y);
  });
  glfwSetScrollCallback(window_, [](GLFWwindow* w, double, double dy) {
    WindowViewer* v = From(w);
    mjv_moveCamera(v->m_, mjMOUSE_ZOOM, 0, -kScrollZoom * dy, &v->scn_,
                   &v->cam_);
  });
}

WindowViewer::~WindowViewer() {
  if (window_) {
    glfwMakeContextCurrent(window_);
    mjr_freeContext(&con_);
  }
  mjv_freeScene(&scn_);
  // no glfwTerminate: it crashes with some Linux drivers (MuJoCo's samples)
  if (window_) glfwDestroyWindow(window_);
}

void WindowViewer::OnKey(int key, int action, int mods) {
  if (action == GLFW_RELEASE) return;
  if (hooks_.key && hooks_.key(key, mods, pert_.select)) return;
  switch (key) {
    case GLFW_KEY_ESCAPE:
      glfwSetWindowShouldClose(window_, GLFW_TRUE);
      break;
    case GLFW_KEY_SPACE:
      paused_ = !paused_;
      pacer_.Resync();
      break;
    case GLFW_KEY_RIGHT:
      step_once_ = paused_;
      break;
    case GLFW_KEY_BACKSPACE:
      reset_ = true;
      break;
    case GLFW_KEY_F1:
      overlay_.help = !overlay_.help;
      break;
    default:
      break;
  }
}

void WindowViewer::OnButton(int button, int action, int mods) {
  glfwGetCursorPos(window_, &last_x_, &last_y_);
  if (action == GLFW_RELEASE) {
    if (pert_.active) released_body_ = pert_.select;
    pert_.active = 0;
    return;
  }
  // double-click: the same button twice within kDoubleClickSeconds
  const double now = glfwGetTime();
  if (button == last_press_button_ &&
      now - last_press_time_ < kDoubleClickSeconds) {
    click_ = {button, last_x_, last_y_};
    last_press_time_ = -1;
  } else {
    last_press_time_ = now;
    last_press_button_ = button;
  }
  // ctrl + drag perturbs the selected body
  if ((mods & GLFW_MOD_CONTROL) && pert_.select > 0) {
    pert_.active =
        button == GLFW_MOUSE_BUTTON_RIGHT ? mjPERT_TRANSLATE : mjPERT_ROTATE;
    mjv_initPerturb(m_, d_, &scn_, &pert_);
  }
}

void WindowViewer::OnMove(double x, double y) {
  const bool left = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT);
  const bool right = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_RIGHT);
  const bool middle = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_MIDDLE);
  const double dx = x - last_x_, dy = y - last_y_;
  last_x_ = x;
  last_y_ = y;
  if (!left && !right && !middle) return;
  int width, height;
  glfwGetWindowSize(window_, &width, &height);
  if (height <= 0) return;
  const bool shift = glfwGetKey(window_, GLFW_KEY_LEFT_SHIFT) ||
                     glfwGetKey(window_, GLFW_KEY_RIGHT_SHIFT);
  mjtMouse action = mjMOUSE_ZOOM;
  if (right) {
    action = shift ? mjMOUSE_MOVE_H : mjMOUSE_MOVE_V;
  } else if (left) {
    action = shift ? mjMOUSE_ROTATE_H : mjMOUSE_ROTATE_V;
  }
  if (pert_.active) {
    mjv_movePerturb(m_, d_, action, dx / height, dy / height, &scn_, &pert_);
  } else {
    mjv_moveCamera(m_, action, dx / height, dy / height, &scn_, &cam_);
  }
}

void WindowViewer::Select(const Click& click) {
  int width, height;
  glfwGetWindowSize(window_, &width, &height);
  if (width <= 0 || height <= 0) return;
  mjtNum point[3];
  int geom = -1, skin = -1;
  const int body =
      mjv_select(m_, d_, &opt_, mjtNum(width) / height, click.x / width,
                 (height - click.y) / height, &scn_, point, &geom, &skin);
  if (click.button == GLFW_MOUSE_BUTTON_RIGHT) {
    if (body >= 0) mju_copy3(cam_.lookat, point);  // centre on the point
    return;
  }
  pert_.active = 0;
  pert_.select = body > 0 ? body : 0;  // the world body is "nothing"
  pert_.skinselect = body > 0 ? skin : -1;
  if (body > 0) {
    mjtNum offset[3];
    mju_sub3(offset, point, d_->xpos + 3 * body);
    mju_mulMatTVec(pert_.localpos, d_->xmat + 9 * body, offset, 3, 3);
  }
}

void WindowViewer::Step() {
  // the mouse force acts on the selected body only while dragging
  if (released_body_ > 0) mju_zero(d_->xfrc_applied + 6 * released_body_, 6);
  released_body_ = 0;
  if (pert_.active) {
    mju_zero(d_->xfrc_applied + 6 * pert_.select, 6);
    mjv_applyPerturbPose(m_, d_, &pert_, 0);
    mjv_applyPerturbForce(m_, d_, &pert_);
  }
  hooks_.step();
}

void WindowViewer::Simulate() {
  if (reset_) {
    reset_ = false;
    hooks_.reset();
    pert_.active = 0;
    pacer_.Resync();
  }
  if (click_.button >= 0) {
    Select(click_);
    click_ = {};
  }
  if (!paused_) {
    pacer_.Advance(
        d_, [this] { Step(); }, std::chrono::duration<double>(kStepBudget));
    return;
  }
  if (pert_.active) {
    mjv_applyPerturbPose(m_, d_, &pert_, 1);
    mj_forward(m_, d_);
  }
  if (step_once_) {
    step_once_ = false;
    Step();
  }
}

void WindowViewer::RenderFrame(bool capture) {
  int width, height;
  glfwGetFramebufferSize(window_, &width, &height);
  const mjrRect viewport = {0, 0, width, height};
  mjv_updateScene(m_, d_, &opt_, &pert_, &cam_, mjCAT_ALL, &scn_);
  overlay_.dropped_geoms =
      DecorateScene(scene_, options_, hooks_, &scratch_, &scn_).dropped;
  mjr_render(viewport, &scn_, &con_);
  if (options_.show_overlay) {
    overlay_.time = d_->time;
    overlay_.paused = paused_;
    overlay_.selected_body = pert_.select;
    overlay_.body_name = pert_.select > 0 ? scene_.BodyName(pert_.select) : "";
    overlay_.object_state = pert_.select > 0 && hooks_.object_state
                                ? hooks_.object_state(pert_.select)
                                : "";
    DrawOverlay(overlay_, viewport, &con_);
    if (overlay_.help && !hooks_.help_keys.empty()) {
      mjr_overlay(mjFONT_NORMAL, mjGRID_BOTTOMLEFT, viewport,
                  hooks_.help_keys.c_str(), hooks_.help_actions.c_str(),
                  &con_);
    }
  }
  if (capture && width > 1 && height > 1) {
    // even size: yuv420p video needs it
    rgb_width_ = width & ~1;
    rgb_height_ = height & ~1;
    rgb_.resize(3 * static_cast<size_t>(rgb_width_) * rgb_height_);
    mjr_readPixels(rgb_.data(), nullptr, {0, 0, rgb_width_, rgb_height_},
                   &con_);
    FlipRowsInPlace(rgb_width_, rgb_height_, &rgb_);
  }
}

void WindowViewer::Run() {
  const bool record = !options_.record.empty();
  int frame = 0;
  while (!glfwWindowShouldClose(window_) &&
         (options_.frames == 0 || frame < options_.frames)) {
    glfwPollEvents();
    Simulate();
    RenderFrame(record);
    if (record && !rgb_.empty()) {
      if (!video_) {
        video_ = std::make_unique<VideoRecorder>(options_.record, rgb_width_,
                                                 rgb_height_, kViewerFps);
      }
      video_->AddFrame(rgb_);
    }
    glfwSwapBuffers(window_);
    ++frame;
  }
  if (!options_.screenshot.empty()) {
    if (!record) RenderFrame(true);  // the back buffer holds the last frame
    WritePng(options_.screenshot, rgb_width_, rgb_height_, rgb_);
  }
  if (video_) video_->Close();
}

}  // namespace

int RunWindowViewer(Scene& scene, const ViewerOptions& options,
                    const ViewerHooks& hooks) {
  ValidateViewerOptions(options);
  WindowViewer viewer(scene, options, hooks);
  viewer.Open();
  viewer.Run();
  return 0;
}

}  // namespace objik::sim
