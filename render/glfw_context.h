#pragma once
// GLFW window backend: a window with a GL 3.3 core context, loaded through glad with
// glfwGetProcAddress. Input reaches the app as render/input.h events (key presses and scroll,
// delivered during poll_events()) and the polled pointer; GLFW types stay in this module.
#include <functional>
#include <memory>
#include <string>

#include "render/context.h"
#include "render/input.h"

struct GLFWwindow;

namespace seaway::render {

class GlfwContext final : public GlContext {
 public:
  /// Opens a window. Throws seaway::Error with one clear line when there is no display
  /// ("no display: … use `seaway snapshot` for headless rendering") or no GL 3.3.
  GlfwContext(int width, int height, const std::string& title, bool visible = true);
  ~GlfwContext() override;
  void make_current() override;
  int width() const override;   ///< framebuffer width [px]
  int height() const override;  ///< framebuffer height [px]
  void swap() override;
  std::string description() const override;
  GLFWwindow* window() const { return window_; }
  bool should_close() const;

  /// Handlers for presses (and auto-repeats) of the keys render::Key names, and for the
  /// scroll wheel (dy > 0 away from the user). Install them before the ImGui layer, which
  /// chains its own callbacks to them.
  void set_key_handler(std::function<void(const KeyEvent&)> on_key);
  void set_scroll_handler(std::function<void(double dy)> on_scroll);
  /// Processes pending window events (the handlers run here).
  void poll_events();
  PointerState pointer() const;

 private:
  static void key_callback(GLFWwindow* w, int key, int scancode, int action, int mods);
  static void scroll_callback(GLFWwindow* w, double dx, double dy);
  GLFWwindow* window_ = nullptr;
  std::function<void(const KeyEvent&)> on_key_;
  std::function<void(double)> on_scroll_;
};

}  // namespace seaway::render
