#pragma once
// GLSL 330 core sources of the renderer.
namespace seaway::render::shaders {

// shared by sky and water: sky radiance toward direction d (world, z up)
inline constexpr const char* kSkyFunction = R"(
uniform vec3 u_sun_dir;
uniform vec3 u_light;  // the illuminant: colour × level of day, dusk or night (1, 1, 1 by day)
vec3 sky_day(vec3 d) {
  vec3 horizon = vec3(0.80, 0.86, 0.92);
  vec3 zenith = vec3(0.16, 0.36, 0.70);
  float h = clamp(d.z, 0.0, 1.0);
  vec3 c = mix(horizon, zenith, pow(h, 0.45));
  if (d.z < 0.0) c = horizon * (1.0 + 0.4 * d.z);
  float s = max(dot(normalize(d), u_sun_dir), 0.0);
  c += vec3(1.0, 0.92, 0.75) * (pow(s, 1800.0) * 8.0 + pow(s, 12.0) * 0.18);
  return c;
}
vec3 sky_color(vec3 d) { return sky_day(d) * u_light + vec3(0.002, 0.003, 0.006); }
)";

inline constexpr const char* kSkyVertex = R"(#version 330 core
out vec2 v_ndc;
void main() {
  vec2 p = vec2((gl_VertexID == 1) ? 3.0 : -1.0, (gl_VertexID == 2) ? 3.0 : -1.0);
  v_ndc = p;
  gl_Position = vec4(p, 1.0, 1.0);
}
)";

inline constexpr const char* kSkyFragment = R"(
in vec2 v_ndc;
uniform mat4 u_inv_view_proj;
uniform vec3 u_eye;
out vec4 o_color;
void main() {
  vec4 w = u_inv_view_proj * vec4(v_ndc, 1.0, 1.0);
  vec3 d = normalize(w.xyz / w.w - u_eye);
  o_color = vec4(sky_color(d), 1.0);
}
)";

inline constexpr const char* kWaterVertex = R"(
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;
uniform mat4 u_view_proj;
uniform vec3 u_origin;
uniform sampler2D u_wake;  // r: Kelvin wave height [m], g: foam [0, 1] (world square)
uniform vec3 u_wake_box;   // lower-left corner x, y and side [m]; side 0 = no wake
uniform vec3 u_eye;
out vec3 v_pos;
out vec3 v_normal;
out vec3 v_haze;  // the horizon haze toward the vertex
void main() {
  v_pos = a_pos + u_origin;
  v_normal = a_normal;
  if (u_wake_box.z > 0.0) {  // the wake's height is added to the drawn surface only
    vec2 uv = (v_pos.xy - u_wake_box.xy) / u_wake_box.z;
    if (all(greaterThan(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0))))
      v_pos.z += textureLod(u_wake, uv, 0.0).r;
  }
  // the colour of the horizon haze toward the vertex, per vertex (it varies slowly with the
  // azimuth; the fog's share, steep in distance, stays per pixel)
  vec2 d = v_pos.xy - u_eye.xy;
  v_haze = sky_color(vec3(d / max(length(d), 1e-6), 0.0));
  gl_Position = u_view_proj * vec4(v_pos, 1.0);
}
)";

inline constexpr const char* kWaterFragment = R"(
in vec3 v_pos;
in vec3 v_normal;
in vec3 v_haze;
uniform vec3 u_eye;
uniform float u_fog_distance;
uniform int u_wireframe;
uniform sampler2D u_wake;
uniform vec3 u_wake_box;
uniform sampler2D u_caps;  // whitecap coverage [0, 1] (world grid)
uniform vec4 u_caps_box;   // lower-left x, y, size x, size y [m]; size 0 = none
out vec4 o_color;
// value noise in world metres: the foam's texture (cells of about 1/scale m)
// an integer hash of the lattice point (a few integer operations instead of a sin per corner)
float hash(vec2 p) {
  uvec2 q = uvec2(ivec2(p));
  uint h = (q.x * 0x8da6b343u) ^ (q.y * 0xd8163841u);
  h ^= h >> 16;
  h *= 0x7feb352du;
  h ^= h >> 15;
  return float(h >> 8) * (1.0 / 16777216.0);
}
float vnoise(vec2 p) {
  vec2 i = floor(p), f = fract(p);
  f = f * f * (3.0 - 2.0 * f);
  return mix(mix(hash(i), hash(i + vec2(1, 0)), f.x), mix(hash(i + vec2(0, 1)), hash(i + vec2(1, 1)), f.x), f.y);
}
void main() {
  if (u_wireframe == 1) { o_color = vec4(0.92, 0.96, 1.0, 1.0); return; }
  vec3 V = normalize(u_eye - v_pos);
  vec3 N = normalize(v_normal);
  float foam = 0.0;
  if (u_wake_box.z > 0.0) {
    // one filtered fetch (the texture's own level of detail): g the foam, b and a the Kelvin
    // pattern's slope (written by the wake pass)
    vec2 uv = (v_pos.xy - u_wake_box.xy) / u_wake_box.z;
    vec4 wk = texture(u_wake, uv);
    if (all(greaterThan(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0)))) {
      N = normalize(N / max(N.z, 0.05) - vec3(wk.ba, 0.0));
      foam = wk.g;
    }
  }
  float caps = 0.0;
  if (u_caps_box.z > 0.0) {
    vec2 uv = (v_pos.xy - u_caps_box.xy) / u_caps_box.zw;
    if (all(greaterThan(uv, vec2(0.0))) && all(lessThan(uv, vec2(1.0))))
      caps = texture(u_caps, uv).r;
  }
  float nv0 = dot(N, V);
  float nv = nv0;
  if (nv < 0.02) { N = normalize(N + (0.02 - nv) * V); nv = dot(N, V); }
  // Schlick's Fresnel with F0 = 0.02 (water, n = 1.33)
  float m = 1.0 - clamp(nv, 0.0, 1.0), m2 = m * m;
  float F = 0.02 + 0.98 * m2 * m2 * m;
  vec3 R = reflect(-V, N);
  R.z = abs(R.z);
  vec3 refl = sky_color(R);
  // water body: darker looking down, greener at grazing angles; a little sun scattering
  vec3 deep = vec3(0.01, 0.07, 0.13);
  vec3 grazing = vec3(0.03, 0.20, 0.24);
  vec3 body = mix(grazing, deep, clamp(nv, 0.0, 1.0));
  body += vec3(0.0, 0.05, 0.04) * max(dot(N, u_sun_dir), 0.0);
  vec3 c = mix(body * u_light, refl, F);
  // sun glitter
  float g = max(dot(R, u_sun_dir), 0.0);
  c += vec3(1.0, 0.9, 0.7) * u_light * (pow(g, 900.0) * 2.5 + pow(g, 40.0) * 0.05);
  // foam (wake trail, bow wave, whitecaps): white, lit by sun and sky, broken up by noise so
  // that a coverage c covers about a share c of the surface
  float dist = length(u_eye - v_pos);
  float cover = clamp(foam + caps, 0.0, 1.0);
  if (cover > 0.0) {
    float n = 0.6 * vnoise(v_pos.xy * 0.35) + 0.4 * vnoise(v_pos.xy * 1.3);
    float a = smoothstep(1.0 - cover, 1.0 - cover + 0.25, n);
    // far away the noise's cells are below a pixel: the mean coverage instead
    a = mix(a, cover, clamp(dist / 1200.0, 0.0, 1.0)) * min(1.0, 2.0 * cover + 0.3);
    vec3 white = (vec3(0.86, 0.90, 0.93) * (0.55 + 0.45 * max(dot(N, u_sun_dir), 0.0)) + 0.12) * u_light;
    c = mix(c, white, a);
  }
  c = min(c, vec3(1.0));
  // distance fog toward the horizon haze (its colour from the vertex shader)
  float fog = 1.0 - exp(-dist / u_fog_distance);
  o_color = vec4(mix(c, v_haze, fog), 1.0);
}
)";

inline constexpr const char* kMeshVertex = R"(#version 330 core
layout(location = 0) in vec3 a_pos;
layout(location = 1) in vec3 a_normal;  // (0, 0, 0) when the mesh has no normals
uniform mat4 u_view_proj;
uniform mat4 u_model;
out vec3 v_pos;
out vec3 v_normal;
void main() {
  vec4 w = u_model * vec4(a_pos, 1.0);
  v_pos = w.xyz;
  v_normal = mat3(u_model) * a_normal;  // rotation only: normals stay normal
  gl_Position = u_view_proj * w;
}
)";

inline constexpr const char* kMeshFragment = R"(
in vec3 v_pos;
in vec3 v_normal;
uniform vec3 u_eye;
uniform vec3 u_color;
uniform float u_alpha;
uniform float u_fog_distance;
uniform int u_has_normals;
uniform float u_roughness;
uniform float u_metalness;
uniform vec3 u_emissive;
out vec4 o_color;
void main() {
  // smooth shading from the mesh's normals; without them flat shading from the screen-space
  // derivatives of the world position
  vec3 F = normalize(cross(dFdx(v_pos), dFdy(v_pos)));
  vec3 V = normalize(u_eye - v_pos);
  if (dot(F, V) < 0.0) F = -F;
  vec3 N = F;
  if (u_has_normals != 0 && dot(v_normal, v_normal) > 1e-12) {
    N = normalize(v_normal);
    if (dot(N, V) < 0.0) N = -N;  // seen from inside (an open model): light the near side
  }
  float diffuse = max(dot(N, u_sun_dir), 0.0);
  float sky = 0.5 + 0.5 * N.z;
  vec3 albedo = u_color * (1.0 - u_metalness);
  vec3 c = albedo * (0.25 + 0.25 * sky + 0.75 * diffuse) * u_light;
  // Blinn-Phong sun highlight: exponent 2/r^4 - 2 (r = roughness), normalised by (s + 8)/8pi,
  // reflectance 0.04 (dielectric) to the base colour (metal); none for r = 1
  if (u_roughness < 0.99 && diffuse > 0.0) {
    float r2 = u_roughness * u_roughness;
    float s = clamp(2.0 / (r2 * r2) - 2.0, 1.0, 2048.0);
    vec3 H = normalize(V + u_sun_dir);
    vec3 F0 = mix(vec3(0.04), u_color, u_metalness);
    c += F0 * u_light * diffuse * pow(max(dot(N, H), 0.0), s) * (s + 8.0) / 25.13;
  }
  // lit windows: shown as the illuminant falls below 35 % (night)
  float lum = dot(u_light, vec3(0.2126, 0.7152, 0.0722));
  c += u_emissive * clamp((0.35 - lum) / 0.3, 0.0, 1.0);
  float dist = length(u_eye - v_pos);
  float fog = 1.0 - exp(-dist / u_fog_distance);
  c = mix(c, sky_color(normalize(vec3(-V.xy, 0.0))), fog);
  o_color = vec4(c, u_alpha);
}
)";

// the wake pass: a ribbon along each vessel's track drawn top-down into a world-square
// texture; per fragment the track coordinates (s behind the bow along the track, d across it)
// give the Kelvin pattern's height and the foam (docs/rendering.md, "Wakes")
inline constexpr const char* kWakeVertex = R"(#version 330 core
layout(location = 0) in vec2 a_xy;     // world x, y relative to the texture's centre [m]
layout(location = 1) in vec4 a_track;  // s [m], d [m], U [m/s], age [s]
layout(location = 2) in vec2 a_amp;    // Kelvin amplitude [m], trail foam [0, 1] at the sample
uniform float u_half;      // half the texture's side [m]
uniform float u_max_age;   // [s]
out vec4 v_track;
out vec2 v_amp;
void main() {
  v_track = a_track;
  v_amp = a_amp;
  // newer samples in front: where the ribbon overlaps itself in a turn, the newer wake wins
  gl_Position = vec4(a_xy / u_half, clamp(a_track.w / u_max_age, 0.0, 1.0) * 1.98 - 0.99, 1.0);
}
)";

inline constexpr const char* kWakeFragment = R"(#version 330 core
in vec4 v_track;
in vec2 v_amp;
uniform float u_length, u_beam, u_depth, u_decay, u_bow, u_g, u_max_age;
out vec4 o_wake;
// Far-field Kelvin pattern of a point source moving at U (stationary phase of the Havelock
// integral: Lighthill 1978 §3.10, Newman 1977 §6.19): behind the source at distance x along
// the track and y across, waves of direction θ from the track with k = k0 sec²θ, k0 = g/U²;
// stationary where y/x = T/(1 + 2T²), T = |tan θ|, i.e. T = (1 ∓ √(1 − 8τ²))/(4τ), τ = y/x,
// real only inside τ ≤ 1/√8 (the cusp, 19.47°). Phase ψ = k0 x (1 + T²)^{3/2}/(1 + 2T²),
// |ψ''| = k0 x (1 + T²)^{3/2} √(1 − 8τ²); amplitude ∝ A(θ) √(2π/|ψ''|) with a submerged
// source's A(θ) ∝ sec³θ exp(−k0 f sec²θ) (Wehausen & Laitone 1960 §13). Normalised so the
// transverse wave on the track (θ = 0) has amplitude 1 at x = L, decaying as √(L/x). Near the
// cusp the divergence of 1/√|ψ''| is capped at the Airy scale (k0 x)^{-1/3} and outside it
// the pattern decays over the same scale (not the exact uniform asymptotics).
float kelvin(float x, float y, float k0) {
  float X = k0 * x;
  float tau = y / x;
  const float tc = 0.35355339;
  float airy = pow(X, -2.0 / 3.0);
  float t = min(tau, tc);
  float D = sqrt(max(1.0 - 8.0 * t * t, 0.0));
  float Deff = sqrt(D * D + airy);
  float T1 = t < 1e-4 ? t : (1.0 - D) / (4.0 * t);
  float T2 = t < 1e-4 ? 1e4 : (1.0 + D) / (4.0 * t);
  float eta = 0.0;
  for (int j = 0; j < 2; ++j) {
    float T = j == 0 ? T1 : T2;
    float s2 = 1.0 + T * T;  // sec²θ
    float s3 = s2 * sqrt(s2);
    float psi = X * s3 / (1.0 + 2.0 * T * T);
    float a = s3 * exp(-k0 * u_depth * (s2 - 1.0)) / sqrt(s3 * Deff);
    eta += a * sin(psi + (j == 0 ? 0.78539816 : -0.78539816));
  }
  if (tau > tc) {
    float z = (tau - tc) / tc * 8.0 / airy;
    eta *= exp(-0.6667 * z * sqrt(z));
  }
  return eta * sqrt(u_length / max(x, 0.25 * u_length));
}
void main() {
  float s = v_track.x, d = v_track.y, U = v_track.z, age = v_track.w;
  float ad = abs(d);
  float fade = 1.0 - smoothstep(0.7 * u_max_age, u_max_age, age);  // the ribbon's far end
  float eta = 0.0;
  if (U > 0.2 && s > 1.0) {
    float k0 = u_g / (U * U);
    float lambda = 6.2831853 / k0;
    eta = v_amp.x * kelvin(s, ad, k0) * smoothstep(0.0, lambda, s) * fade;
  }
  // the turbulent trail behind the stern: half-width b/2 (1 + age/8 s)^{1/3}, foam decaying
  // as exp(−age/decay) (the sample's strength set by the physics side)
  float behind = s - u_length;
  float foam = 0.0;
  if (behind > -0.05 * u_length) {
    float w = 0.5 * u_beam * pow(1.0 + age / 8.0, 1.0 / 3.0);
    float across = 1.0 - smoothstep(0.6 * w, w, ad);
    float start = smoothstep(-0.05 * u_length, 0.05 * u_length, behind);
    foam = v_amp.y * exp(-age / u_decay) * across * start * fade;
  }
  // bow-wave foam: along both sides from the stem, spreading at the cusp angle, over the
  // first half of the hull, strength u_bow (the physics side's bow relative velocity)
  if (u_bow > 0.0 && s > -0.03 * u_length && s < 0.6 * u_length) {
    float edge = 0.5 * u_beam * clamp(s / (0.1 * u_length), 0.3, 1.0) + 0.25 * max(s, 0.0);
    float band = exp(-pow((ad - edge) / (0.08 * u_beam + 0.05 * max(s, 0.0)), 2.0));
    float along = 1.0 - smoothstep(0.1 * u_length, 0.6 * u_length, s);
    foam = max(foam, u_bow * band * along);
  }
  o_wake = vec4(eta, foam, 0.0, 1.0);
}
)";

// the wake as the water reads it: r height, g foam, b and a the height's gradient (∂η/∂x,
// ∂η/∂y) by central differences over two texels, so that the water needs one filtered fetch
// (the mipmaps average the gradient like the height)
inline constexpr const char* kWakeGradientFragment = R"(#version 330 core
uniform sampler2D u_raw;  // the wake pass's texture: r height [m], g foam
uniform float u_texel;    // [m]
out vec4 o_wake;
void main() {
  ivec2 p = ivec2(gl_FragCoord.xy), hi = textureSize(u_raw, 0) - 1;
  vec4 c = texelFetch(u_raw, p, 0);
  float hx = texelFetch(u_raw, min(p + ivec2(1, 0), hi), 0).r -
             texelFetch(u_raw, max(p - ivec2(1, 0), ivec2(0)), 0).r;
  float hy = texelFetch(u_raw, min(p + ivec2(0, 1), hi), 0).r -
             texelFetch(u_raw, max(p - ivec2(0, 1), ivec2(0)), 0).r;
  o_wake = vec4(c.r, c.g, vec2(hx, hy) / (2.0 * u_texel));
}
)";

// bow spray: point sprites thrown up and out from the stem, alpha from the spray strength
inline constexpr const char* kSprayVertex = R"(#version 330 core
layout(location = 0) in vec4 a_p;  // world position [m], alpha
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform float u_px_per_m;
out float v_alpha;
void main() {
  gl_Position = u_view_proj * vec4(a_p.xyz, 1.0);
  v_alpha = a_p.w;
  gl_PointSize = clamp(1.2 * u_px_per_m / max(length(a_p.xyz - u_eye), 1.0), 1.0, 24.0);
}
)";

inline constexpr const char* kSprayFragment = R"(#version 330 core
in float v_alpha;
uniform vec3 u_light;  // the scene's illuminant (day, dusk, night), as the foam on the water
out vec4 o_color;
void main() {
  vec2 q = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(q, q);
  if (r2 > 1.0) discard;
  // white water under the scene's light (as by day when the illuminant is 1)
  o_color = vec4(vec3(0.93, 0.95, 0.97) * u_light, v_alpha * (1.0 - r2));
}
)";

// navigation lights: glowing point sprites (additive), at least a few pixels at any range
inline constexpr const char* kLightVertex = R"(#version 330 core
layout(location = 0) in vec3 a_p;
layout(location = 1) in vec3 a_color;
uniform mat4 u_view_proj;
uniform vec3 u_eye;
uniform float u_px_per_m;
out vec3 v_color;
void main() {
  gl_Position = u_view_proj * vec4(a_p, 1.0);
  v_color = a_color;
  gl_PointSize = clamp(2.5 * u_px_per_m / max(length(a_p - u_eye), 1.0), 7.0, 40.0);
}
)";

inline constexpr const char* kLightFragment = R"(#version 330 core
in vec3 v_color;
out vec4 o_color;
void main() {
  vec2 q = gl_PointCoord * 2.0 - 1.0;
  float r2 = dot(q, q);
  if (r2 > 1.0) discard;
  float core = 1.0 - smoothstep(0.0, 0.3, r2), glow = (1.0 - r2) * 0.9;
  o_color = vec4(v_color * min(core + glow, 1.2) + vec3(core * 0.2), 1.0);
}
)";

inline constexpr const char* kOverlayVertex = R"(#version 330 core
layout(location = 0) in vec2 a_ndc;
uniform float u_aspect;
void main() { gl_Position = vec4(a_ndc.x / u_aspect, a_ndc.y, 0.0, 1.0); }
)";

inline constexpr const char* kOverlayFragment = R"(#version 330 core
out vec4 o_color;
void main() { o_color = vec4(0.02, 0.02, 0.02, 1.0); }
)";

// Fast approximate anti-aliasing of the finished frame (after Lottes 2009, "FXAA", NVIDIA white
// paper; written here from its description). Where the luma's local contrast exceeds a
// threshold: the edge's orientation from the 3×3 neighbourhood's second differences, its side
// from the steeper luma step; then a walk along the edge, both ways, until the luma leaves the
// edge's mean (the edge's two ends); a pixel on the side of the nearer end that is not its own
// takes a share 0.5 − d/(d₁ + d₂) of its neighbour across the edge (bilinear filtering blends
// them), so long near-horizontal steps turn into ramps; and a pixel standing out of its
// neighbourhood (sub-pixel detail) at least a share by how much.
//
// Two passes, so that a flat pixel costs five fetches and nothing else: the first copies the
// frame and writes the depth 0 on an edge and 1 where the pixel is flat; the second, the
// anti-aliasing proper, is drawn at depth 1 with the test GREATER, so llvmpipe's early depth
// test skips its shading on every block without an edge. (On llvmpipe an `if` does not skip
// work, both sides run; a `discard` does, but a shader that can discard takes llvmpipe's slow
// path on every block: a full-screen pass that discards at once costs 16 ms of CPU at 1280×720,
// one that writes a constant 2.5.)
inline constexpr const char* kFxaaNeighbourhood = R"(#version 330 core
uniform sampler2D u_color;
out vec4 o_color;
float luma(vec3 c) { return dot(c, vec3(0.299, 0.587, 0.114)); }
// the pixel and its four neighbours by unfiltered texel fetches (much cheaper than filtered on
// llvmpipe): the centre's colour, then the lumas m, n, s, e, w
ivec2 px, hi_px;
vec3 cm;
float m, n, s, e, w, lo, hi, range;
void neighbourhood() {
  px = ivec2(gl_FragCoord.xy);
  hi_px = textureSize(u_color, 0) - 1;
  cm = texelFetch(u_color, px, 0).rgb;
  m = luma(cm);
  n = luma(texelFetch(u_color, min(px + ivec2(0, 1), hi_px), 0).rgb);
  s = luma(texelFetch(u_color, max(px - ivec2(0, 1), ivec2(0)), 0).rgb);
  e = luma(texelFetch(u_color, min(px + ivec2(1, 0), hi_px), 0).rgb);
  w = luma(texelFetch(u_color, max(px - ivec2(1, 0), ivec2(0)), 0).rgb);
  lo = min(m, min(min(n, s), min(e, w)));
  hi = max(m, max(max(n, s), max(e, w)));
  range = hi - lo;
}
bool on_edge() { return range >= max(0.0625, 0.125 * hi); }
)";

// the first pass: the copy, and the edge mask in the depth
inline constexpr const char* kFxaaEdgeFragment = R"(
void main() {
  neighbourhood();
  o_color = vec4(cm, 1.0);
  gl_FragDepth = on_edge() ? 0.0 : 1.0;
}
)";

// the second pass: run only where the first found an edge
inline constexpr const char* kFxaaFragment = R"(
uniform vec2 u_texel;  // 1 / size
float luma_at(vec2 uv) { return luma(texture(u_color, uv).rgb); }
const int kSteps = 6;
const float kStep[6] = float[](1.0, 1.5, 2.0, 2.0, 4.0, 8.0);
void main() {
  neighbourhood();
  vec2 uv = (vec2(px) + 0.5) * u_texel;
  float nw = luma(texelFetch(u_color, clamp(px + ivec2(-1, 1), ivec2(0), hi_px), 0).rgb);
  float ne = luma(texelFetch(u_color, clamp(px + ivec2(1, 1), ivec2(0), hi_px), 0).rgb);
  float sw = luma(texelFetch(u_color, clamp(px + ivec2(-1, -1), ivec2(0), hi_px), 0).rgb);
  float se = luma(texelFetch(u_color, clamp(px + ivec2(1, -1), ivec2(0), hi_px), 0).rgb);
  // a horizontal edge changes along y: second differences across rows against across columns
  float eh = abs(nw + ne - 2.0 * n) + 2.0 * abs(w + e - 2.0 * m) + abs(sw + se - 2.0 * s);
  float ev = abs(nw + sw - 2.0 * w) + 2.0 * abs(n + s - 2.0 * m) + abs(ne + se - 2.0 * e);
  bool horizontal = eh >= ev;
  float a = horizontal ? s : w, b = horizontal ? n : e;
  float across = horizontal ? u_texel.y : u_texel.x;  // toward b
  float side = b, grad = abs(b - m);
  if (abs(a - m) >= abs(b - m)) { across = -across; side = a; grad = abs(a - m); }
  float edge = 0.5 * (m + side);
  // walk along the edge on its boundary (half a texel across), both ways, to its ends
  vec2 along = horizontal ? vec2(u_texel.x, 0.0) : vec2(0.0, u_texel.y);
  vec2 p0 = uv + (horizontal ? vec2(0.0, 0.5 * across) : vec2(0.5 * across, 0.0));
  vec2 p1 = p0, p2 = p0;
  float d1 = 0.0, d2 = 0.0, l1 = edge, l2 = edge;
  bool done1 = false, done2 = false;
  for (int i = 0; i < kSteps && !(done1 && done2); ++i) {
    if (!done1) { p1 -= along * kStep[i]; d1 += kStep[i]; l1 = luma_at(p1); done1 = abs(l1 - edge) >= 0.25 * grad; }
    if (!done2) { p2 += along * kStep[i]; d2 += kStep[i]; l2 = luma_at(p2); done2 = abs(l2 - edge) >= 0.25 * grad; }
  }
  bool nearer1 = d1 < d2;
  float dn = min(d1, d2), ln = nearer1 ? l1 : l2;
  // the pixel blends only when the nearer end goes the other way from it about the edge's mean
  float blend = ((m < edge) != (ln < edge)) ? 0.5 - dn / (d1 + d2) : 0.0;
  // sub-pixel detail: how far the pixel stands out of the neighbourhood's mean, eased
  float mean = (2.0 * (n + s + e + w) + nw + ne + sw + se) / 12.0;
  float sub = smoothstep(0.0, 1.0, clamp(abs(mean - m) / range, 0.0, 1.0));
  float share = max(blend, 0.75 * sub * sub);
  vec2 off = horizontal ? vec2(0.0, across * share) : vec2(across * share, 0.0);
  o_color = vec4(texture(u_color, uv + off).rgb, 1.0);
}
)";

}  // namespace seaway::render::shaders
