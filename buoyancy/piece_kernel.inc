// The one formula of the whole-triangle integration (buoyancy/piece_kernel.h), included by
// piece_kernel.cpp (portable) and piece_kernel_avx2.cpp inside an unnamed namespace that
// defines V: four doubles, one triangle each, with V(double) (broadcast), V::load(const
// double*) (four consecutive values), + − *, sqrt(V), abs(V), pick_positive(x, a, b) (a where
// x > 0, else b), all_zero(V) and lane(V, i).

struct V3v {
  V x, y, z;
};

inline V3v load3(const double* base, std::size_t stride, int row, std::size_t t) {
  return {V::load(base + std::size_t(row) * stride + t),
          V::load(base + std::size_t(row + 1) * stride + t),
          V::load(base + std::size_t(row + 2) * stride + t)};
}
inline V3v operator+(const V3v& a, const V3v& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
inline V3v operator-(const V3v& a, const V3v& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
inline V3v operator*(const V& s, const V3v& a) { return {s * a.x, s * a.y, s * a.z}; }
inline V dot(const V3v& a, const V3v& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
inline V3v cross(const V3v& a, const V3v& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
inline V3v broadcast3(const double* d) { return {V(d[0]), V(d[1]), V(d[2])}; }
inline void add_to(V3v& acc, const V3v& a) { acc = acc + a; }

// lanes added in the order ((0 + 1) + 2) + 3
inline double reduce(const V& v) { return ((lane(v, 0) + lane(v, 1)) + lane(v, 2)) + lane(v, 3); }
inline void reduce3(const V3v& v, double* out) {
  out[0] = reduce(v.x);
  out[1] = reduce(v.y);
  out[2] = reduce(v.z);
}

template <bool kDrag>
void whole_triangles(const WholeTriangles& in, WholeTriangleSums& out) {
  const double* G = in.geometry;
  const double* S = in.state;
  const std::size_t st = in.stride;
  const V third(1.0 / 3.0), twelfth(1.0 / 12.0), three(3.0), zero(0.0);
  const V3v ez = broadcast3(in.ez), vb = broadcast3(in.v), wb = broadcast3(in.w);
  const V lin(in.linear), cdp(in.half_rho_cd_pressure), cds(in.half_rho_cd_suction);
  const V kf(in.friction), vbx(in.v[0]);
  const V3v z3{zero, zero, zero};
  V3v fp = z3, mp = z3, fd = z3, md = z3, ff = z3, mf = z3;
  V area = zero, volume = zero;
  for (std::size_t t = 0; t < in.n; t += 4) {
    const V mask = V::load(S + std::size_t(kMask) * st + t);
    if (all_zero(mask)) continue;  // four dry or clipped triangles
    const V p0 = V::load(S + std::size_t(kP0) * st + t);
    const V p1 = V::load(S + std::size_t(kP1) * st + t);
    const V p2 = V::load(S + std::size_t(kP2) * st + t);
    const V dsum = V::load(S + std::size_t(kDepthSum) * st + t);
    const V3v an = load3(G, st, kAnx, t), rc = load3(G, st, kRcx, t);
    const V3v q0 = load3(G, st, kQ0x, t), q1 = load3(G, st, kQ1x, t), q2 = load3(G, st, kQ2x, t);
    const V a = mask * V::load(G + std::size_t(kArea) * st + t);
    area = area + a;
    // volume below the surface: ∫ (z − η) n_z dA = −(e_z · an) Σd / 3
    volume = volume - (dot(ez, an) * dsum) * third;
    // pressure linear over the triangle (0 when masked: p = 0)
    const V sp = p0 + p1 + p2;
    const V3v s = twelfth * ((three * sp) * rc + p0 * q0 + p1 * q1 + p2 * q2);
    fp = fp - (sp * third) * an;
    mp = mp - cross(s, an);
    if constexpr (kDrag) {
      const V3v uw = third * load3(S, st, kUsx, t);
      const V3v vrel = vb + cross(wb, rc) - uw;
      const V3v n = load3(G, st, kNx, t);
      const V vn = dot(vrel, n);
      const V vp = in.steady_pressure_drag ? vbx * n.x : vn;
      const V cd = pick_positive(vp, cdp, cds);
      // F_p = −A [C_L v_n + ½ ρ C_D |v_n| v_n] n
      const V3v fpd = (zero - a * (lin * vp + (cd * abs(vp)) * vp)) * n;
      // F_f = −½ ρ C_F (1 + k) A |v_t| v_t
      const V3v vt = vrel - vn * n;
      const V3v ffr = (zero - (kf * a) * sqrt(dot(vt, vt))) * vt;
      add_to(fd, fpd);
      add_to(md, cross(rc, fpd));
      add_to(ff, ffr);
      add_to(mf, cross(rc, ffr));
    }
  }
  reduce3(fp, out.pressure_force);
  reduce3(mp, out.pressure_moment);
  reduce3(fd, out.drag_force);
  reduce3(md, out.drag_moment);
  reduce3(ff, out.friction_force);
  reduce3(mf, out.friction_moment);
  out.area = reduce(area);
  out.volume = reduce(volume);
}

inline void integrate_lanes(const WholeTriangles& in, WholeTriangleSums& out) {
  if (in.with_drag)
    whole_triangles<true>(in, out);
  else
    whole_triangles<false>(in, out);
}
