#pragma once
// The OpenGL 3.3 core renderer: sky with a sun, the ocean from the buffer it is handed (water
// shader: Fresnel reflection of the sky, sun glitter, colour with view angle, distance fog),
// lit hull meshes, translucent ghost hulls, and a periscope reticle. Renders into a 4× MSAA
// framebuffer resolved into the context's default framebuffer, or (fxaa) into a single-sample
// texture drawn into it through a fast approximate anti-aliasing pass (render/shaders.h). On
// Mesa's llvmpipe (docs/benchmarks.md) the issue-29 frame costs 1.7× with 4× MSAA of what it
// costs without anti-aliasing, 1.5× with the pass.
#include <memory>

#include "render/context.h"
#include "render/image.h"
#include "render/scene.h"

namespace seaway::render {

struct FrameStats {
  std::size_t ocean_triangles = 0;  ///< ocean triangles submitted (after culling)
  std::size_t mesh_triangles = 0;
  std::size_t wake_triangles = 0;   ///< wake ribbon triangles drawn into the wake texture
  std::size_t spray_particles = 0;  ///< bow spray point sprites drawn
};

/// The wake texture: kWakeTexels² texels over a world square of side kWakeSideM centred on
/// the camera's eye (snapped to a texel); wakes outside it are not drawn.
inline constexpr int kWakeTexels = 512;
inline constexpr double kWakeSideM = 1024.0;

class Renderer {
 public:
  /// ctx must be current; samples = MSAA samples (0 or 1: none); fxaa: no MSAA, the
  /// anti-aliasing pass instead.
  explicit Renderer(GlContext& ctx, int samples = 4, bool fxaa = false);
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  /// Uploads a mesh (body frame) and returns its id for MeshInstance::mesh.
  int add_mesh(const MeshData& mesh);
  /// Draws one frame into the context's default framebuffer.
  void draw(const SceneView& view);
  /// The default framebuffer as an image (top row first).
  Image read_image() const;
  const FrameStats& last_stats() const { return stats_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  FrameStats stats_;
};

}  // namespace seaway::render
