#include "render/renderer.h"

#include <Eigen/Dense>
#include <cmath>
#include <string>
#include <vector>

#include "core/error.h"
#include "render/gl.h"
#include "render/shaders.h"

namespace seaway::render {

namespace {

GLuint compile(GLenum type, const std::string& src, const char* name) {
  const GLuint s = glCreateShader(type);
  const char* p = src.c_str();
  glShaderSource(s, 1, &p, nullptr);
  glCompileShader(s);
  GLint ok = 0;
  glGetShaderiv(s, GL_COMPILE_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetShaderInfoLog(s, sizeof log, nullptr, log);
    throw Error(std::string("shader ") + name + ": " + log);
  }
  return s;
}

GLuint program(const std::string& vs, const std::string& fs, const char* name) {
  const GLuint p = glCreateProgram();
  const GLuint v = compile(GL_VERTEX_SHADER, vs, name), f = compile(GL_FRAGMENT_SHADER, fs, name);
  glAttachShader(p, v);
  glAttachShader(p, f);
  glLinkProgram(p);
  glDeleteShader(v);
  glDeleteShader(f);
  GLint ok = 0;
  glGetProgramiv(p, GL_LINK_STATUS, &ok);
  if (!ok) {
    char log[2048];
    glGetProgramInfoLog(p, sizeof log, nullptr, log);
    throw Error(std::string("program ") + name + ": " + log);
  }
  return p;
}

std::string with_sky(const char* fragment) {
  return std::string("#version 330 core\n") + shaders::kSkyFunction + fragment;
}

// a vertex shader (its source without the #version line) that calls sky_color
std::string with_sky_vertex(const char* vertex) {
  return std::string("#version 330 core\n") + shaders::kSkyFunction + vertex;
}

void set_mat4(GLuint prog, const char* name, const Eigen::Matrix4f& m) {
  glUniformMatrix4fv(glGetUniformLocation(prog, name), 1, GL_FALSE, m.data());
}
void set_vec3(GLuint prog, const char* name, const Eigen::Vector3d& v) {
  glUniform3f(glGetUniformLocation(prog, name), float(v.x()), float(v.y()), float(v.z()));
}

// periscope reticle in "aspect-corrected NDC" (x divided by the aspect in the shader)
std::vector<float> reticle_lines() {
  std::vector<float> v;
  auto line = [&](float x0, float y0, float x1, float y1) { v.insert(v.end(), {x0, y0, x1, y1}); };
  const float gap = 0.04f;
  line(-0.9f, 0.0f, -gap, 0.0f);
  line(gap, 0.0f, 0.9f, 0.0f);
  line(0.0f, -0.7f, 0.0f, -gap);
  line(0.0f, gap, 0.0f, 0.5f);
  for (int i = 1; i <= 8; ++i) {  // stadia ticks along the horizontal line
    const float x = 0.1f * i, h = (i % 2 == 0) ? 0.05f : 0.025f;
    line(x, -h, x, h);
    line(-x, -h, -x, h);
  }
  const int n = 96;  // outer circle
  for (int i = 0; i < n; ++i) {
    const float a0 = 6.2831853f * i / n, a1 = 6.2831853f * (i + 1) / n;
    line(0.95f * std::cos(a0), 0.95f * std::sin(a0), 0.95f * std::cos(a1), 0.95f * std::sin(a1));
  }
  return v;
}

}  // namespace

struct Renderer::Impl {
  GlContext& ctx;
  int samples;
  bool fxaa;
  int fb_w = 0, fb_h = 0;
  GLuint fbo = 0, color_rb = 0, depth_rb = 0;
  // with fxaa: the frame as a texture, and the two passes that draw it anti-aliased into the
  // default framebuffer (whose depth buffer holds their edge mask)
  GLuint color_tex = 0, fxaa_edge_prog = 0, fxaa_prog = 0;
  GLuint sky_prog = 0, water_prog = 0, mesh_prog = 0, overlay_prog = 0;
  GLuint wake_prog = 0, spray_prog = 0, light_prog = 0;
  GLuint light_vao = 0, light_vbo = 0;
  std::vector<float> light_pts;
  // the wake texture (RGBA16F, world square around the eye) and its framebuffer
  GLuint wake_fbo = 0, wake_tex = 0, wake_depth = 0, wake_vao = 0, wake_vbo = 0;
  // the wake as the water reads it: height, foam and the height's gradient, with mipmaps
  GLuint grad_fbo = 0, grad_tex = 0, grad_prog = 0;
  GLuint spray_vao = 0, spray_vbo = 0;
  GLuint caps_tex = 0, dummy_tex = 0;
  std::uint64_t caps_serial = ~0ull;
  int caps_nx = 0, caps_ny = 0;
  std::vector<float> ribbon, spray;
  GLuint empty_vao = 0;
  GLuint ocean_vao = 0, ocean_vbo_pos = 0, ocean_vbo_nrm = 0, ocean_ibo = 0;
  std::uint64_t ocean_topology = ~0ull;
  std::size_t ocean_index_count = 0;
  GLuint reticle_vao = 0, reticle_vbo = 0;
  GLsizei reticle_count = 0;
  struct Mesh {
    GLuint vao, vbo, ibo, nbo;
    GLsizei count;
    bool normals;
  };
  std::vector<Mesh> meshes;

  Impl(GlContext& c, int s, bool f) : ctx(c), samples(s), fxaa(f) {}

  // (re)allocates the multisample colour and depth buffers for a w×h framebuffer (with fxaa:
  // a single-sample colour texture the anti-aliasing passes read)
  void allocate(int w, int h) {
    glBindFramebuffer(GL_FRAMEBUFFER, fbo);
    if (fxaa) {
      glBindTexture(GL_TEXTURE_2D, color_tex);
      glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, w, h, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
      glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
      glBindTexture(GL_TEXTURE_2D, 0);
      glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, color_tex, 0);
    } else {
      glBindRenderbuffer(GL_RENDERBUFFER, color_rb);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, w, h);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, color_rb);
    }
    glBindRenderbuffer(GL_RENDERBUFFER, depth_rb);
    glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, w, h);
    glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depth_rb);
    if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
      throw Error("renderer: the multisample framebuffer is incomplete");
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    fb_w = w;
    fb_h = h;
  }
};

Renderer::Renderer(GlContext& ctx, int samples, bool fxaa)
    : impl_(std::make_unique<Impl>(ctx, samples, fxaa)) {
  Impl& I = *impl_;
  ctx.make_current();
  const int w = ctx.width(), h = ctx.height();
  GLint max_samples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &max_samples);
  I.samples = fxaa ? 0 : std::min(std::max(samples, 0), int(max_samples));
  glGenFramebuffers(1, &I.fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, I.fbo);
  glGenRenderbuffers(1, &I.color_rb);
  glGenRenderbuffers(1, &I.depth_rb);
  glGenTextures(1, &I.color_tex);
  I.allocate(w, h);
  if (fxaa) {
    // the passes keep their edge mask in the default framebuffer's depth buffer (both contexts
    // ask for one of 24 bits)
    GLint depth_bits = 0;
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glGetFramebufferAttachmentParameteriv(GL_FRAMEBUFFER, GL_DEPTH,
                                          GL_FRAMEBUFFER_ATTACHMENT_DEPTH_SIZE, &depth_bits);
    if (depth_bits < 16)
      throw Error("renderer: FXAA needs a depth buffer in the default framebuffer (it has " +
                  std::to_string(depth_bits) + " bits); use --aa msaa or none");
    const std::string common = shaders::kFxaaNeighbourhood;
    I.fxaa_edge_prog =
        program(shaders::kSkyVertex, common + shaders::kFxaaEdgeFragment, "fxaa edges");
    I.fxaa_prog = program(shaders::kSkyVertex, common + shaders::kFxaaFragment, "fxaa");
  }

  I.sky_prog = program(shaders::kSkyVertex, with_sky(shaders::kSkyFragment), "sky");
  I.water_prog =
      program(with_sky_vertex(shaders::kWaterVertex), with_sky(shaders::kWaterFragment), "water");
  I.mesh_prog = program(shaders::kMeshVertex, with_sky(shaders::kMeshFragment), "mesh");
  I.overlay_prog = program(shaders::kOverlayVertex, shaders::kOverlayFragment, "overlay");
  I.wake_prog = program(shaders::kWakeVertex, shaders::kWakeFragment, "wake");
  I.spray_prog = program(shaders::kSprayVertex, shaders::kSprayFragment, "spray");
  I.light_prog = program(shaders::kLightVertex, shaders::kLightFragment, "light");
  I.grad_prog = program(shaders::kSkyVertex, shaders::kWakeGradientFragment, "wake gradient");
  glGenVertexArrays(1, &I.light_vao);
  glBindVertexArray(I.light_vao);
  glGenBuffers(1, &I.light_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, I.light_vbo);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float),
                        reinterpret_cast<const void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(0);
  glEnableVertexAttribArray(1);
  glBindVertexArray(0);
  glGenVertexArrays(1, &I.empty_vao);

  // wake: a float colour texture (height, foam) and a depth buffer (newest sample wins); then
  // the texture the water reads, with the height's gradient and mipmaps
  for (GLuint* t : {&I.wake_tex, &I.grad_tex}) {
    glGenTextures(1, t);
    glBindTexture(GL_TEXTURE_2D, *t);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, kWakeTexels, kWakeTexels, 0, GL_RGBA, GL_FLOAT,
                 nullptr);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER,
                    *t == I.grad_tex ? GL_LINEAR_MIPMAP_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER,
                    *t == I.grad_tex ? GL_LINEAR : GL_NEAREST);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
    if (*t == I.grad_tex) glGenerateMipmap(GL_TEXTURE_2D);
  }
  glGenFramebuffers(1, &I.grad_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, I.grad_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, I.grad_tex, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("renderer: the wake gradient framebuffer is incomplete");
  glBindTexture(GL_TEXTURE_2D, I.wake_tex);
  glGenRenderbuffers(1, &I.wake_depth);
  glBindRenderbuffer(GL_RENDERBUFFER, I.wake_depth);
  glRenderbufferStorage(GL_RENDERBUFFER, GL_DEPTH_COMPONENT24, kWakeTexels, kWakeTexels);
  glGenFramebuffers(1, &I.wake_fbo);
  glBindFramebuffer(GL_FRAMEBUFFER, I.wake_fbo);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, I.wake_tex, 0);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, I.wake_depth);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    throw Error("renderer: the wake framebuffer is incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glGenVertexArrays(1, &I.wake_vao);
  glBindVertexArray(I.wake_vao);
  glGenBuffers(1, &I.wake_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, I.wake_vbo);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 8 * sizeof(float), nullptr);
  glVertexAttribPointer(1, 4, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                        reinterpret_cast<const void*>(2 * sizeof(float)));
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, 8 * sizeof(float),
                        reinterpret_cast<const void*>(6 * sizeof(float)));
  for (GLuint a = 0; a < 3; ++a) glEnableVertexAttribArray(a);
  glGenVertexArrays(1, &I.spray_vao);
  glBindVertexArray(I.spray_vao);
  glGenBuffers(1, &I.spray_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, I.spray_vbo);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glBindVertexArray(0);
  // whitecaps: a single-channel float texture; a 1×1 zero texture when there are none
  for (GLuint* t : {&I.caps_tex, &I.dummy_tex}) {
    glGenTextures(1, t);
    glBindTexture(GL_TEXTURE_2D, *t);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
    glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  }
  const float zero[4] = {0, 0, 0, 0};
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA16F, 1, 1, 0, GL_RGBA, GL_FLOAT, zero);
  glBindTexture(GL_TEXTURE_2D, 0);

  glGenVertexArrays(1, &I.ocean_vao);
  glBindVertexArray(I.ocean_vao);
  glGenBuffers(1, &I.ocean_vbo_pos);
  glBindBuffer(GL_ARRAY_BUFFER, I.ocean_vbo_pos);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glGenBuffers(1, &I.ocean_vbo_nrm);
  glBindBuffer(GL_ARRAY_BUFFER, I.ocean_vbo_nrm);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(1);
  glGenBuffers(1, &I.ocean_ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, I.ocean_ibo);

  const std::vector<float> ret = reticle_lines();
  I.reticle_count = static_cast<GLsizei>(ret.size() / 2);
  glGenVertexArrays(1, &I.reticle_vao);
  glBindVertexArray(I.reticle_vao);
  glGenBuffers(1, &I.reticle_vbo);
  glBindBuffer(GL_ARRAY_BUFFER, I.reticle_vbo);
  glBufferData(GL_ARRAY_BUFFER, ret.size() * sizeof(float), ret.data(), GL_STATIC_DRAW);
  glVertexAttribPointer(0, 2, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  glBindVertexArray(0);
  check_gl("renderer setup");
}

Renderer::~Renderer() {
  Impl& I = *impl_;
  for (auto& m : I.meshes) {
    glDeleteVertexArrays(1, &m.vao);
    glDeleteBuffers(1, &m.vbo);
    glDeleteBuffers(1, &m.ibo);
    if (m.normals) glDeleteBuffers(1, &m.nbo);
  }
  const GLuint bufs[] = {I.ocean_vbo_pos, I.ocean_vbo_nrm, I.ocean_ibo,
                         I.reticle_vbo,   I.wake_vbo,      I.spray_vbo};
  glDeleteBuffers(6, bufs);
  const GLuint vaos[] = {I.ocean_vao, I.reticle_vao, I.empty_vao, I.wake_vao, I.spray_vao};
  glDeleteVertexArrays(5, vaos);
  for (GLuint p :
       {I.sky_prog, I.water_prog, I.mesh_prog, I.overlay_prog, I.wake_prog, I.spray_prog})
    glDeleteProgram(p);
  const GLuint texs[] = {I.wake_tex, I.caps_tex, I.dummy_tex, I.grad_tex};
  glDeleteTextures(4, texs);
  glDeleteFramebuffers(1, &I.grad_fbo);
  glDeleteProgram(I.grad_prog);
  glDeleteRenderbuffers(1, &I.wake_depth);
  glDeleteFramebuffers(1, &I.wake_fbo);
  glDeleteRenderbuffers(1, &I.color_rb);
  glDeleteRenderbuffers(1, &I.depth_rb);
  glDeleteTextures(1, &I.color_tex);
  if (I.fxaa) {
    glDeleteProgram(I.fxaa_edge_prog);
    glDeleteProgram(I.fxaa_prog);
  }
  glDeleteFramebuffers(1, &I.fbo);
}

int Renderer::add_mesh(const MeshData& mesh) {
  SEAWAY_CHECK(mesh.positions.size() % 3 == 0 && mesh.indices.size() % 3 == 0, "bad mesh arrays");
  Impl::Mesh m{};
  glGenVertexArrays(1, &m.vao);
  glBindVertexArray(m.vao);
  glGenBuffers(1, &m.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, m.vbo);
  glBufferData(GL_ARRAY_BUFFER, mesh.positions.size() * sizeof(float), mesh.positions.data(),
               GL_STATIC_DRAW);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
  glEnableVertexAttribArray(0);
  m.normals = !mesh.normals.empty();
  if (m.normals) {
    SEAWAY_CHECK(mesh.normals.size() == mesh.positions.size(), "normals: one per vertex");
    glGenBuffers(1, &m.nbo);
    glBindBuffer(GL_ARRAY_BUFFER, m.nbo);
    glBufferData(GL_ARRAY_BUFFER, mesh.normals.size() * sizeof(float), mesh.normals.data(),
                 GL_STATIC_DRAW);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 0, nullptr);
    glEnableVertexAttribArray(1);
  } else {
    glVertexAttrib3f(1, 0.0f, 0.0f, 0.0f);
  }
  glGenBuffers(1, &m.ibo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, m.ibo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, mesh.indices.size() * sizeof(std::uint32_t),
               mesh.indices.data(), GL_STATIC_DRAW);
  m.count = static_cast<GLsizei>(mesh.indices.size());
  glBindVertexArray(0);
  impl_->meshes.push_back(m);
  check_gl("add_mesh");
  return static_cast<int>(impl_->meshes.size() - 1);
}

namespace {

std::uint32_t mix_hash(std::uint32_t x) {  // integer hash (a fixed seed per spray particle)
  x ^= x >> 16;
  x *= 0x7feb352du;
  x ^= x >> 15;
  x *= 0x846ca68bu;
  x ^= x >> 16;
  return x;
}
double unit_hash(std::uint32_t i, std::uint32_t k) {
  return double(mix_hash(i * 0x9e3779b9u + k * 0x85ebca6bu + 1u)) / 4294967296.0;
}

constexpr double kCuspTan = 0.35355339059327373;  // tan 19.47° = 1/√8

}  // namespace

// the wake pass: every source's track ribbon into the wake texture (centred at c, world xy)
static std::size_t draw_wakes(GLuint prog, GLuint fbo, GLuint tex, GLuint vao, GLuint vbo,
                              std::vector<float>& ribbon, const std::vector<WakeSource>& wakes,
                              const Eigen::Vector2d& c) {
  const double half = 0.5 * kWakeSideM;
  std::vector<std::pair<GLint, GLsizei>> strips;
  ribbon.clear();
  for (const WakeSource& w : wakes) {
    if (w.track.empty()) continue;
    const GLint first = GLint(ribbon.size() / 8);
    auto push = [&](const Eigen::Vector2d& bow, const Eigen::Vector2d& dir, double s,
                    const WakePoint& p) {
      const Eigen::Vector2d n(-dir.y(), dir.x());
      const double W = 1.3 * kCuspTan * std::max(s, 0.0) + w.beam_m + 10.0;
      for (double side : {1.0, -1.0}) {
        const Eigen::Vector2d q = bow + side * W * n - c;
        ribbon.insert(ribbon.end(),
                      {float(q.x()), float(q.y()), float(s), float(side * W), float(p.speed_m_s),
                       float(p.age_s), float(p.kelvin_amplitude_m), float(p.trail_foam)});
      }
    };
    const WakePoint& p0 = w.track.front();
    push(p0.bow_W + 0.05 * w.length_m * p0.dir_W, p0.dir_W, -0.05 * w.length_m, p0);
    double s = 0.0;
    for (std::size_t i = 0; i < w.track.size(); ++i) {
      if (i > 0) s += (w.track[i].bow_W - w.track[i - 1].bow_W).norm();
      push(w.track[i].bow_W, w.track[i].dir_W, s, w.track[i]);
    }
    strips.emplace_back(first, GLsizei(ribbon.size() / 8) - first);
  }
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, kWakeTexels, kWakeTexels);
  glClearColor(0, 0, 0, 0);
  glClearDepth(1.0);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_BLEND);
  glUseProgram(prog);
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, ribbon.size() * sizeof(float), ribbon.data(), GL_STREAM_DRAW);
  auto u = [&](const char* name, double v) {
    glUniform1f(glGetUniformLocation(prog, name), float(v));
  };
  u("u_half", half);
  u("u_g", 9.81);
  std::size_t tris = 0;
  std::size_t k = 0;
  for (const WakeSource& w : wakes) {
    if (w.track.empty()) continue;
    u("u_length", w.length_m);
    u("u_beam", w.beam_m);
    u("u_depth", w.source_depth_m);
    u("u_decay", std::max(w.trail_decay_s, 1e-3));
    u("u_bow", w.bow_foam);
    u("u_max_age", std::max(w.track.back().age_s, 1.0));
    glDrawArrays(GL_TRIANGLE_STRIP, strips[k].first, strips[k].second);
    tris += std::size_t(std::max(strips[k].second - 2, 0));
    ++k;
  }
  (void)tex;
  return tris;
}

// the texture the water reads: height and foam with the height's central differences (one
// full-texture pass), then its mipmaps
static void wake_gradient(GLuint prog, GLuint fbo, GLuint raw, GLuint grad, GLuint vao) {
  glBindFramebuffer(GL_FRAMEBUFFER, fbo);
  glViewport(0, 0, kWakeTexels, kWakeTexels);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  glUseProgram(prog);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, raw);
  glUniform1i(glGetUniformLocation(prog, "u_raw"), 0);
  glUniform1f(glGetUniformLocation(prog, "u_texel"), float(kWakeSideM / kWakeTexels));
  glBindVertexArray(vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindTexture(GL_TEXTURE_2D, grad);
  glGenerateMipmap(GL_TEXTURE_2D);
  glBindTexture(GL_TEXTURE_2D, 0);
}

void Renderer::draw(const SceneView& view) {
  Impl& I = *impl_;
  stats_ = {};
  const int w = I.ctx.width(), h = I.ctx.height();
  if (w < 1 || h < 1) return;  // minimised window
  if (w != I.fb_w || h != I.fb_h) I.allocate(w, h);
  // wakes first (into their own texture), whitecaps uploaded when they changed
  const double texel = kWakeSideM / kWakeTexels;
  const Eigen::Vector2d wake_c(texel * std::round(view.camera.eye_W.x() / texel),
                               texel * std::round(view.camera.eye_W.y() / texel));
  const bool wakes = !view.wakes.empty();
  if (wakes) {
    stats_.wake_triangles = draw_wakes(I.wake_prog, I.wake_fbo, I.wake_tex, I.wake_vao, I.wake_vbo,
                                       I.ribbon, view.wakes, wake_c);
    wake_gradient(I.grad_prog, I.grad_fbo, I.wake_tex, I.grad_tex, I.empty_vao);
  }
  const FoamGrid* caps = view.whitecaps;
  if (caps && caps->nx > 0 && caps->ny > 0 && caps->serial != I.caps_serial) {
    glBindTexture(GL_TEXTURE_2D, I.caps_tex);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 4);
    glTexImage2D(GL_TEXTURE_2D, 0, GL_R32F, caps->nx, caps->ny, 0, GL_RED, GL_FLOAT,
                 caps->coverage);
    glBindTexture(GL_TEXTURE_2D, 0);
    I.caps_serial = caps->serial;
  }
  const double aspect = double(w) / double(h);
  const Eigen::Matrix4f V = view.camera.view(), P = view.camera.projection(aspect);
  const Eigen::Matrix4f VP = P * V;
  const Eigen::Vector3d eye = view.camera.eye_W;
  const Eigen::Vector3d sun = view.lighting.sun_dir_W.normalized();
  const float fog = static_cast<float>(view.lighting.fog_distance_m);

  glBindFramebuffer(GL_FRAMEBUFFER, I.fbo);
  glViewport(0, 0, w, h);
  glClearColor(0, 0, 0, 1);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);

  glEnable(GL_DEPTH_TEST);
  glDepthMask(GL_TRUE);
  glDepthFunc(GL_LESS);

  // front to back, so that llvmpipe's early depth test skips the shading of what is hidden:
  // the opaque hulls, then the ocean, then the sky where neither is
  auto draw_meshes = [&](int pass) {
    glUseProgram(I.mesh_prog);
    set_mat4(I.mesh_prog, "u_view_proj", VP);
    set_vec3(I.mesh_prog, "u_eye", eye);
    set_vec3(I.mesh_prog, "u_sun_dir", sun);
    set_vec3(I.mesh_prog, "u_light", view.lighting.light);
    glUniform1f(glGetUniformLocation(I.mesh_prog, "u_fog_distance"), fog);
    for (const MeshInstance& m : view.meshes) {
      if ((m.alpha < 1.0f) != (pass == 1)) continue;
      SEAWAY_CHECK(m.mesh >= 0 && m.mesh < int(I.meshes.size()), "unknown mesh id");
      Eigen::Matrix4d M = Eigen::Matrix4d::Identity();
      M.block<3, 3>(0, 0) = m.R_WB;
      M.block<3, 1>(0, 3) = m.p_WB;
      set_mat4(I.mesh_prog, "u_model", M.cast<float>());
      glUniform3f(glGetUniformLocation(I.mesh_prog, "u_color"), m.color[0], m.color[1], m.color[2]);
      glUniform1f(glGetUniformLocation(I.mesh_prog, "u_alpha"), m.alpha);
      glUniform1f(glGetUniformLocation(I.mesh_prog, "u_roughness"), m.roughness);
      glUniform1f(glGetUniformLocation(I.mesh_prog, "u_metalness"), m.metalness);
      glUniform3f(glGetUniformLocation(I.mesh_prog, "u_emissive"), m.emissive[0], m.emissive[1],
                  m.emissive[2]);
      const auto& g = I.meshes[m.mesh];
      glUniform1i(glGetUniformLocation(I.mesh_prog, "u_has_normals"), g.normals ? 1 : 0);
      if (!g.normals) glVertexAttrib3f(1, 0.0f, 0.0f, 0.0f);
      glBindVertexArray(g.vao);
      glDrawElements(GL_TRIANGLES, g.count, GL_UNSIGNED_INT, nullptr);
      stats_.mesh_triangles += g.count / 3;
    }
  };
  draw_meshes(0);

  // ocean
  if (view.ocean && view.ocean->vertex_count > 0) {
    const OceanView& o = *view.ocean;
    glBindVertexArray(I.ocean_vao);
    glBindBuffer(GL_ARRAY_BUFFER, I.ocean_vbo_pos);
    glBufferData(GL_ARRAY_BUFFER, o.vertex_count * 3 * sizeof(float), o.positions, GL_STREAM_DRAW);
    glBindBuffer(GL_ARRAY_BUFFER, I.ocean_vbo_nrm);
    glBufferData(GL_ARRAY_BUFFER, o.vertex_count * 3 * sizeof(float), o.normals, GL_STREAM_DRAW);
    if (o.topology_id != I.ocean_topology || o.index_count != I.ocean_index_count) {
      glBufferData(GL_ELEMENT_ARRAY_BUFFER, o.index_count * sizeof(std::uint32_t), o.indices,
                   GL_STATIC_DRAW);
      I.ocean_topology = o.topology_id;
      I.ocean_index_count = o.index_count;
    }
    glUseProgram(I.water_prog);
    set_mat4(I.water_prog, "u_view_proj", VP);
    set_vec3(I.water_prog, "u_eye", eye);
    set_vec3(I.water_prog, "u_origin", o.origin_W);
    set_vec3(I.water_prog, "u_sun_dir", sun);
    set_vec3(I.water_prog, "u_light", view.lighting.light);
    glUniform1f(glGetUniformLocation(I.water_prog, "u_fog_distance"), fog);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, wakes ? I.grad_tex : I.dummy_tex);
    glUniform1i(glGetUniformLocation(I.water_prog, "u_wake"), 0);
    glUniform3f(glGetUniformLocation(I.water_prog, "u_wake_box"),
                float(wake_c.x() - 0.5 * kWakeSideM), float(wake_c.y() - 0.5 * kWakeSideM),
                wakes ? float(kWakeSideM) : 0.0f);
    glActiveTexture(GL_TEXTURE1);
    const bool has_caps = caps && caps->nx > 0 && caps->ny > 0;
    glBindTexture(GL_TEXTURE_2D, has_caps ? I.caps_tex : I.dummy_tex);
    glUniform1i(glGetUniformLocation(I.water_prog, "u_caps"), 1);
    if (has_caps) {
      // texel centres at the grid's nodes
      const double sp = caps->spacing_m;
      glUniform4f(glGetUniformLocation(I.water_prog, "u_caps_box"),
                  float(caps->origin_W.x() - 0.5 * sp), float(caps->origin_W.y() - 0.5 * sp),
                  float(caps->nx * sp), float(caps->ny * sp));
    } else {
      glUniform4f(glGetUniformLocation(I.water_prog, "u_caps_box"), 0, 0, 0, 0);
    }
    glActiveTexture(GL_TEXTURE0);
    auto draw_ranges = [&] {
      if (o.ranges.empty()) {
        glDrawElements(GL_TRIANGLES, GLsizei(o.index_count), GL_UNSIGNED_INT, nullptr);
        stats_.ocean_triangles += o.index_count / 3;
      } else {
        for (const auto& [first, count] : o.ranges) {
          glDrawElements(GL_TRIANGLES, GLsizei(count), GL_UNSIGNED_INT,
                         reinterpret_cast<const void*>(first * sizeof(std::uint32_t)));
          stats_.ocean_triangles += count / 3;
        }
      }
    };
    glUniform1i(glGetUniformLocation(I.water_prog, "u_wireframe"), 0);
    if (o.wireframe) {
      glEnable(GL_POLYGON_OFFSET_FILL);
      glPolygonOffset(1.0f, 1.0f);
    }
    draw_ranges();
    if (o.wireframe) {
      glDisable(GL_POLYGON_OFFSET_FILL);
      glPolygonMode(GL_FRONT_AND_BACK, GL_LINE);
      glUniform1i(glGetUniformLocation(I.water_prog, "u_wireframe"), 1);
      const std::size_t tris = stats_.ocean_triangles;
      draw_ranges();
      stats_.ocean_triangles = tris;
      glPolygonMode(GL_FRONT_AND_BACK, GL_FILL);
    }
  }

  // sky: a full-screen triangle at the far plane (depth 1), drawn where nothing else is
  glDepthFunc(GL_LEQUAL);
  glDepthMask(GL_FALSE);
  glUseProgram(I.sky_prog);
  set_mat4(I.sky_prog, "u_inv_view_proj", VP.inverse());
  set_vec3(I.sky_prog, "u_eye", eye);
  set_vec3(I.sky_prog, "u_sun_dir", sun);
  set_vec3(I.sky_prog, "u_light", view.lighting.light);
  glBindVertexArray(I.empty_vao);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthFunc(GL_LESS);

  // translucent ghosts (no depth write)
  {
    glEnable(GL_BLEND);
    // colour blended; the frame's alpha kept at 1 (an RGBA PNG of a frame whose alpha the
    // ghost lowered showed it over the viewer's background: pale at dusk and night)
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    // a ghost coincides with its physics hull: pull it forward so coplanar faces do not
    // z-fight
    glEnable(GL_POLYGON_OFFSET_FILL);
    glPolygonOffset(-1.0f, -4.0f);
    draw_meshes(1);
  }
  glDisable(GL_POLYGON_OFFSET_FILL);

  // bow spray: droplets thrown up and out from the stem on ballistic paths (g), each with a
  // fixed seed; their number and launch speed follow the source's bow_foam
  I.spray.clear();
  for (const WakeSource& src : view.wakes) {
    if (src.bow_foam <= 0.01 || src.track.empty()) continue;
    const Eigen::Vector2d dir = src.track.front().dir_W;
    const Eigen::Vector2d n(-dir.y(), dir.x());
    const double U = src.track.front().speed_m_s;
    const int count = int(600 * std::min(src.bow_foam, 1.0));
    for (int i = 0; i < count; ++i) {
      const auto id = std::uint32_t(i);
      const double life = 0.8 + 1.2 * unit_hash(id, 1);
      const double tau = std::fmod(view.time_s / life + unit_hash(id, 2), 1.0) * life;
      const double side = (i % 2 == 0) ? 1.0 : -1.0;
      const double aft = 0.12 * src.length_m * unit_hash(id, 3);
      const double up = (1.5 + 6.0 * unit_hash(id, 4)) * std::sqrt(src.bow_foam);
      const double out = (1.0 + 3.0 * unit_hash(id, 5)) * std::sqrt(src.bow_foam);
      const double half_breadth = 0.5 * src.beam_m * std::min(aft / (0.1 * src.length_m), 1.0);
      const Eigen::Vector2d o = src.bow_W.head<2>() - aft * dir + side * half_breadth * n;
      // in the world the droplets keep part of the ship's speed
      const Eigen::Vector2d xy = o + side * out * tau * n + 0.5 * U * tau * dir;
      const double z = src.bow_W.z() + up * tau - 0.5 * 9.81 * tau * tau;
      if (z < src.bow_W.z() - 0.5) continue;
      I.spray.insert(I.spray.end(),
                     {float(xy.x()), float(xy.y()), float(z),
                      float(0.85 * std::min(src.bow_foam, 1.0) * (1.0 - tau / life))});
    }
  }
  if (!I.spray.empty()) {
    glUseProgram(I.spray_prog);
    set_mat4(I.spray_prog, "u_view_proj", VP);
    set_vec3(I.spray_prog, "u_eye", eye);
    set_vec3(I.spray_prog, "u_light", view.lighting.light);
    glUniform1f(glGetUniformLocation(I.spray_prog, "u_px_per_m"),
                float(h / (2.0 * std::tan(0.5 * view.camera.vfov_rad))));
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    glBindVertexArray(I.spray_vao);
    glBindBuffer(GL_ARRAY_BUFFER, I.spray_vbo);
    glBufferData(GL_ARRAY_BUFFER, I.spray.size() * sizeof(float), I.spray.data(), GL_STREAM_DRAW);
    glDrawArrays(GL_POINTS, 0, GLsizei(I.spray.size() / 4));
    stats_.spray_particles = I.spray.size() / 4;
    glDisable(GL_PROGRAM_POINT_SIZE);
  }
  // navigation lights: additive glows, occluded by hulls (depth test), no depth write
  if (!view.lights.empty()) {
    I.light_pts.clear();
    for (const PointLight& l : view.lights)
      I.light_pts.insert(I.light_pts.end(), {float(l.p_W.x()), float(l.p_W.y()), float(l.p_W.z()),
                                             l.color[0], l.color[1], l.color[2]});
    glUseProgram(I.light_prog);
    set_mat4(I.light_prog, "u_view_proj", VP);
    set_vec3(I.light_prog, "u_eye", eye);
    glUniform1f(glGetUniformLocation(I.light_prog, "u_px_per_m"),
                float(h / (2.0 * std::tan(0.5 * view.camera.vfov_rad))));
    glEnable(GL_PROGRAM_POINT_SIZE);
    glEnable(GL_BLEND);
    glBlendFuncSeparate(GL_ONE, GL_ONE, GL_ZERO, GL_ONE);
    glDepthMask(GL_FALSE);
    glBindVertexArray(I.light_vao);
    glBindBuffer(GL_ARRAY_BUFFER, I.light_vbo);
    glBufferData(GL_ARRAY_BUFFER, I.light_pts.size() * sizeof(float), I.light_pts.data(),
                 GL_STREAM_DRAW);
    glDrawArrays(GL_POINTS, 0, GLsizei(view.lights.size()));
    glDisable(GL_PROGRAM_POINT_SIZE);
  }
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);

  if (view.camera.reticle) {
    glDisable(GL_DEPTH_TEST);
    glUseProgram(I.overlay_prog);
    glUniform1f(glGetUniformLocation(I.overlay_prog, "u_aspect"), float(aspect));
    glBindVertexArray(I.reticle_vao);
    glDrawArrays(GL_LINES, 0, I.reticle_count);
    glEnable(GL_DEPTH_TEST);
  }
  glBindVertexArray(0);

  // the frame into the default framebuffer: with fxaa by the two anti-aliasing passes
  // (shaders.h), the copy with the edge mask in the depth, then the edges; else resolved (MSAA)
  // or copied as it is
  if (I.fxaa) {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, w, h);
    glActiveTexture(GL_TEXTURE0);
    glBindTexture(GL_TEXTURE_2D, I.color_tex);
    glBindVertexArray(I.empty_vao);
    glEnable(GL_DEPTH_TEST);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_ALWAYS);
    glUseProgram(I.fxaa_edge_prog);
    glUniform1i(glGetUniformLocation(I.fxaa_edge_prog, "u_color"), 0);
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glDepthMask(GL_FALSE);
    glDepthFunc(GL_GREATER);  // drawn at depth 1: only where the mask is 0
    glUseProgram(I.fxaa_prog);
    glUniform1i(glGetUniformLocation(I.fxaa_prog, "u_color"), 0);
    glUniform2f(glGetUniformLocation(I.fxaa_prog, "u_texel"), 1.0f / float(w), 1.0f / float(h));
    glDrawArrays(GL_TRIANGLES, 0, 3);
    glBindVertexArray(0);
    glBindTexture(GL_TEXTURE_2D, 0);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
  } else {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, I.fbo);
    glBindFramebuffer(GL_DRAW_FRAMEBUFFER, 0);
    glBlitFramebuffer(0, 0, w, h, 0, 0, w, h, GL_COLOR_BUFFER_BIT, GL_NEAREST);
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
  }
  check_gl("draw");
}

Image Renderer::read_image() const {
  const int w = impl_->ctx.width(), h = impl_->ctx.height();
  Image img(w, h);
  std::vector<std::uint8_t> rows(static_cast<std::size_t>(w) * h * 4);
  glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, w, h, GL_RGBA, GL_UNSIGNED_BYTE, rows.data());
  glFinish();
  for (int y = 0; y < h; ++y) {  // GL rows are bottom-up
    std::copy_n(rows.data() + static_cast<std::size_t>(h - 1 - y) * w * 4, w * 4,
                img.rgba.data() + static_cast<std::size_t>(y) * w * 4);
  }
  check_gl("read_image");
  return img;
}

}  // namespace seaway::render
