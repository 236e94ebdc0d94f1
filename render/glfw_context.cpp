#include "render/glfw_context.h"

#include <glad/gl.h>
// clang-format off
#include <GLFW/glfw3.h>
// clang-format on

#include <cstdlib>

#include "core/error.h"

namespace seaway::render {

namespace {
std::string g_glfw_error;
void on_glfw_error(int, const char* msg) { g_glfw_error = msg; }

Key key_of(int glfw_key) {
  switch (glfw_key) {
    case GLFW_KEY_UP:
      return Key::kUp;
    case GLFW_KEY_DOWN:
      return Key::kDown;
    case GLFW_KEY_LEFT:
      return Key::kLeft;
    case GLFW_KEY_RIGHT:
      return Key::kRight;
    case GLFW_KEY_PAGE_UP:
      return Key::kPageUp;
    case GLFW_KEY_PAGE_DOWN:
      return Key::kPageDown;
    case GLFW_KEY_A:
      return Key::kA;
    case GLFW_KEY_C:
      return Key::kC;
    case GLFW_KEY_D:
      return Key::kD;
    case GLFW_KEY_G:
      return Key::kG;
    case GLFW_KEY_L:
      return Key::kL;
    case GLFW_KEY_N:
      return Key::kN;
    case GLFW_KEY_P:
      return Key::kP;
    case GLFW_KEY_Q:
      return Key::kQ;
    case GLFW_KEY_R:
      return Key::kR;
    case GLFW_KEY_S:
      return Key::kS;
    case GLFW_KEY_W:
      return Key::kW;
    case GLFW_KEY_B:
      return Key::kB;
    case GLFW_KEY_V:
      return Key::kV;
    case GLFW_KEY_J:
      return Key::kJ;
    case GLFW_KEY_K:
      return Key::kK;
    case GLFW_KEY_X:
      return Key::kX;
    case GLFW_KEY_TAB:
      return Key::kTab;
    case GLFW_KEY_SPACE:
      return Key::kSpace;
    case GLFW_KEY_EQUAL:
      return Key::kEqual;
    case GLFW_KEY_MINUS:
      return Key::kMinus;
    case GLFW_KEY_KP_ADD:
      return Key::kKeypadAdd;
    case GLFW_KEY_KP_SUBTRACT:
      return Key::kKeypadSubtract;
    case GLFW_KEY_F1:
      return Key::kF1;
    case GLFW_KEY_F12:
      return Key::kF12;
    case GLFW_KEY_ESCAPE:
      return Key::kEscape;
    default:
      return Key::kUnknown;
  }
}
}  // namespace

GlfwContext::GlfwContext(int width, int height, const std::string& title, bool visible) {
  glfwSetErrorCallback(on_glfw_error);
  const char* display = std::getenv("DISPLAY");
  const char* wayland = std::getenv("WAYLAND_DISPLAY");
  if ((!display || !*display) && (!wayland || !*wayland))
    throw Error(
        "no display (DISPLAY is not set): a window needs X11 or Wayland; for headless "
        "rendering use `seaway snapshot`");
  if (!glfwInit())
    throw Error("no display: GLFW cannot start (" + g_glfw_error +
                "); for headless rendering use `seaway snapshot`");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_DEPTH_BITS, 24);  // the default, said: FXAA keeps its edge mask there
  glfwWindowHint(GLFW_VISIBLE, visible ? GLFW_TRUE : GLFW_FALSE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw Error("cannot open a window with OpenGL 3.3 core (" + g_glfw_error + ")");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(1);
  glfwSetWindowUserPointer(window_, this);
  glfwSetKeyCallback(window_, key_callback);
  glfwSetScrollCallback(window_, scroll_callback);
  load_gl([](const char* name) { return reinterpret_cast<void*>(glfwGetProcAddress(name)); },
          "GLFW");
}

GlfwContext::~GlfwContext() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void GlfwContext::make_current() { glfwMakeContextCurrent(window_); }

int GlfwContext::width() const {
  int w, h;
  glfwGetFramebufferSize(window_, &w, &h);
  return w;
}

int GlfwContext::height() const {
  int w, h;
  glfwGetFramebufferSize(window_, &w, &h);
  return h;
}

void GlfwContext::swap() { glfwSwapBuffers(window_); }

bool GlfwContext::should_close() const { return glfwWindowShouldClose(window_); }

void GlfwContext::key_callback(GLFWwindow* w, int key, int, int action, int mods) {
  auto* self = static_cast<GlfwContext*>(glfwGetWindowUserPointer(w));
  if (!self || !self->on_key_ || action == GLFW_RELEASE) return;
  KeyEvent e;
  e.key = key_of(key);
  e.repeat = action == GLFW_REPEAT;
  e.shift = (mods & GLFW_MOD_SHIFT) != 0;
  if (e.key != Key::kUnknown) self->on_key_(e);
}

void GlfwContext::scroll_callback(GLFWwindow* w, double, double dy) {
  auto* self = static_cast<GlfwContext*>(glfwGetWindowUserPointer(w));
  if (self && self->on_scroll_) self->on_scroll_(dy);
}

void GlfwContext::set_key_handler(std::function<void(const KeyEvent&)> on_key) {
  on_key_ = std::move(on_key);
}

void GlfwContext::set_scroll_handler(std::function<void(double)> on_scroll) {
  on_scroll_ = std::move(on_scroll);
}

void GlfwContext::poll_events() { glfwPollEvents(); }

PointerState GlfwContext::pointer() const {
  PointerState p;
  glfwGetCursorPos(window_, &p.x, &p.y);
  p.left_down = glfwGetMouseButton(window_, GLFW_MOUSE_BUTTON_LEFT) == GLFW_PRESS;
  return p;
}

std::string GlfwContext::description() const {
  return std::string("GLFW: ") + reinterpret_cast<const char*>(glGetString(GL_VERSION)) + " / " +
         reinterpret_cast<const char*>(glGetString(GL_RENDERER));
}

}  // namespace seaway::render
