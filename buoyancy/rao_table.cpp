#include "buoyancy/rao_table.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text.h"
#include "ocean/constants.h"

namespace seaway::buoyancy {

using ocean::deg_to_rad;
using ocean::kPi;
using ocean::kTwoPi;
using ocean::rad_to_deg;

namespace {
const char* kDofNames[kDofCount] = {"surge", "sway", "heave", "roll", "pitch", "yaw"};

// index i and weight f such that x ≈ (1−f) g[i] + f g[i+1], clamped to the ends
void bracket(const std::vector<double>& g, double x, std::size_t& i, double& f) {
  if (g.size() == 1 || x <= g.front()) {
    i = 0;
    f = 0.0;
    return;
  }
  if (x >= g.back()) {
    i = g.size() - 2;
    f = 1.0;
    return;
  }
  i = static_cast<std::size_t>(std::upper_bound(g.begin(), g.end(), x) - g.begin()) - 1;
  f = (x - g[i]) / (g[i + 1] - g[i]);
}

double wrap(double a) {
  a = std::fmod(a, kTwoPi);
  return a < 0.0 ? a + kTwoPi : a;
}

// key with a tolerance for values read from text
double snap(double v) { return std::round(v * 1e9) / 1e9; }
}  // namespace

const char* dof_name(Dof d) { return kDofNames[static_cast<int>(d)]; }

Dof dof_from_name(const std::string& name) {
  for (int i = 0; i < kDofCount; ++i)
    if (name == kDofNames[i]) return static_cast<Dof>(i);
  throw Error("unknown degree of freedom '" + name + "' (surge, sway, heave, roll, pitch, yaw)");
}

RaoTable RaoTable::from_entries(const std::vector<Entry>& entries, const std::string& where) {
  RaoTable t;
  for (int d = 0; d < kDofCount; ++d) {
    std::map<std::tuple<double, double, double>, std::complex<double>> cells;
    std::vector<double> sp, mu, om;
    for (const auto& e : entries) {
      if (static_cast<int>(e.dof) != d) continue;
      if (!(std::isfinite(e.speed_m_s) && std::isfinite(e.mu_rad) && e.omega_rad_s > 0.0 &&
            std::isfinite(e.omega_rad_s) && std::isfinite(e.value.real()) &&
            std::isfinite(e.value.imag())))
        throw Error(where + ": " + kDofNames[d] + ": non-finite or non-positive value");
      const double m = snap(wrap(e.mu_rad));
      const auto key = std::make_tuple(snap(e.speed_m_s), m, snap(e.omega_rad_s));
      if (cells.count(key))
        throw Error(where + ": " + kDofNames[d] + ": duplicate entry at speed " + num(e.speed_m_s) +
                    " m/s, heading " + num(rad_to_deg(e.mu_rad)) + " deg, omega " +
                    num(e.omega_rad_s));
      cells[key] = e.value;
      sp.push_back(std::get<0>(key));
      mu.push_back(std::get<1>(key));
      om.push_back(std::get<2>(key));
    }
    if (cells.empty()) continue;
    for (auto* v : {&sp, &mu, &om}) {
      std::sort(v->begin(), v->end());
      v->erase(std::unique(v->begin(), v->end()), v->end());
    }
    Grid& g = t.grids_[d];
    g.present = true;
    g.speeds = sp;
    g.mus = mu;
    g.omegas = om;
    g.half_headings = mu.back() <= kPi + 1e-9;
    // A full grid has exactly speeds × headings × frequencies cells. When the distinct values
    // imply more cells than were read, some are missing: name the first before allocating the
    // grid (a short file listing many distinct values would otherwise allocate gigabytes).
    const double implied = double(sp.size()) * double(mu.size()) * double(om.size());
    if (implied > double(cells.size())) {
      for (std::size_t s = 0; s < sp.size(); ++s)
        for (std::size_t m = 0; m < mu.size(); ++m)
          for (std::size_t w = 0; w < om.size(); ++w)
            if (!cells.count(std::make_tuple(sp[s], mu[m], om[w])))
              throw Error(where + ": " + kDofNames[d] + ": missing entry at speed " + num(sp[s]) +
                          " m/s, heading " + num(rad_to_deg(mu[m])) + " deg, omega " + num(om[w]) +
                          " rad/s (the table must be a full grid)");
    }
    g.v.resize(sp.size() * mu.size() * om.size());
    for (std::size_t s = 0; s < sp.size(); ++s)
      for (std::size_t m = 0; m < mu.size(); ++m)
        for (std::size_t w = 0; w < om.size(); ++w) {
          const auto it = cells.find(std::make_tuple(sp[s], mu[m], om[w]));
          if (it == cells.end())
            throw Error(where + ": " + kDofNames[d] + ": missing entry at speed " + num(sp[s]) +
                        " m/s, heading " + num(rad_to_deg(mu[m])) + " deg, omega " + num(om[w]) +
                        " rad/s (the table must be a full grid)");
          g.v[(s * mu.size() + m) * om.size() + w] = it->second;
        }
  }
  return t;
}

bool RaoTable::covers_omega(Dof d, double omega) const {
  const Grid& g = grids_[static_cast<int>(d)];
  if (!g.present) return false;
  const double tol = 1e-9 * std::max(1.0, std::abs(omega));
  return omega >= g.omegas.front() - tol && omega <= g.omegas.back() + tol;
}

std::pair<double, double> RaoTable::omega_range(Dof d) const {
  const Grid& g = grids_[static_cast<int>(d)];
  if (!g.present) return {NAN, NAN};
  return {g.omegas.front(), g.omegas.back()};
}

std::complex<double> RaoTable::at(Dof d, double speed, double mu, double omega) const {
  const Grid& g = grids_[static_cast<int>(d)];
  if (!g.present) return {0.0, 0.0};
  mu = wrap(mu);
  double sign = 1.0;
  if (g.half_headings && mu > kPi) {
    mu = kTwoPi - mu;  // mirror: starboard seas as port seas
    if (d == Dof::kSway || d == Dof::kRoll || d == Dof::kYaw) sign = -1.0;
  }
  std::size_t si, wi;
  double sf, wf;
  bracket(g.speeds, speed, si, sf);
  bracket(g.omegas, omega, wi, wf);
  // periodic bracket in μ (or clamped when only part of the circle is tabulated)
  std::size_t m0, m1;
  double mf;
  const std::size_t nm = g.mus.size();
  if (nm == 1) {
    m0 = m1 = 0;
    mf = 0.0;
  } else if (!g.half_headings && g.mus.front() + kTwoPi - g.mus.back() < kPi) {
    // full circle: wrap between the last and the first heading
    if (mu < g.mus.front() || mu >= g.mus.back()) {
      m0 = nm - 1;
      m1 = 0;
      const double span = g.mus.front() + kTwoPi - g.mus.back();
      double dm = mu - g.mus.back();
      if (dm < 0.0) dm += kTwoPi;
      mf = dm / span;
    } else {
      bracket(g.mus, mu, m0, mf);
      m1 = m0 + 1;
    }
  } else {
    bracket(g.mus, mu, m0, mf);
    m1 = std::min(m0 + 1, nm - 1);
  }
  auto at_speed = [&](std::size_t s) {
    auto w_interp = [&](std::size_t m) {
      if (g.omegas.size() == 1) return g.get(s, m, 0);
      return (1.0 - wf) * g.get(s, m, wi) + wf * g.get(s, m, wi + 1);
    };
    return (1.0 - mf) * w_interp(m0) + mf * w_interp(m1);
  };
  std::complex<double> v =
      g.speeds.size() == 1 ? at_speed(0) : (1.0 - sf) * at_speed(si) + sf * at_speed(si + 1);
  return sign * v;
}

std::vector<RaoTable::Entry> RaoTable::entries() const {
  std::vector<Entry> out;
  for (int d = 0; d < kDofCount; ++d) {
    const Grid& g = grids_[d];
    if (!g.present) continue;
    for (std::size_t s = 0; s < g.speeds.size(); ++s)
      for (std::size_t m = 0; m < g.mus.size(); ++m)
        for (std::size_t w = 0; w < g.omegas.size(); ++w)
          out.push_back({static_cast<Dof>(d), g.speeds[s], g.mus[m], g.omegas[w], g.get(s, m, w)});
  }
  return out;
}

RaoTable RaoTable::read_csv(const std::filesystem::path& path) {
  const std::string where = path.string();
  std::istringstream in(read_file(path));
  std::string line;
  std::vector<Entry> entries;
  int lineno = 0;
  bool header = false;
  while (std::getline(in, line)) {
    ++lineno;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f;
    std::stringstream ss(line);
    std::string c;
    while (std::getline(ss, c, ',')) f.push_back(c);
    const std::string at = where + ":" + std::to_string(lineno) + ": ";
    if (!header) {
      const std::vector<std::string> want = {"dof",         "speed_m_s", "heading_deg",
                                             "omega_rad_s", "amplitude", "phase_deg"};
      if (f != want)
        throw Error(at +
                    "header must be dof,speed_m_s,heading_deg,omega_rad_s,amplitude,phase_deg");
      header = true;
      continue;
    }
    if (f.size() != 6) throw Error(at + "expected 6 columns, got " + std::to_string(f.size()));
    Entry e{};
    try {
      e.dof = dof_from_name(f[0]);
    } catch (const Error& err) {
      throw Error(at + "dof: " + err.what());
    }
    const char* names[] = {"speed_m_s", "heading_deg", "omega_rad_s", "amplitude", "phase_deg"};
    double v[5];
    for (int i = 0; i < 5; ++i) {
      std::size_t pos = 0;
      try {
        v[i] = std::stod(f[i + 1], &pos);
      } catch (...) {
        pos = 0;
      }
      if (pos != f[i + 1].size() || f[i + 1].empty() || !std::isfinite(v[i]))
        throw Error(at + names[i] + ": expected a finite number, got '" + f[i + 1] + "'");
    }
    if (v[2] <= 0.0) throw Error(at + "omega_rad_s: must be > 0");
    if (v[3] < 0.0) throw Error(at + "amplitude: must be >= 0");
    // within one (dof, speed, heading) block the frequencies must increase
    if (!entries.empty() && entries.back().dof == e.dof && entries.back().speed_m_s == v[0] &&
        entries.back().mu_rad == deg_to_rad(v[1]) && !(v[2] > entries.back().omega_rad_s))
      throw Error(at + "omega_rad_s: frequencies must increase within a dof/speed/heading block (" +
                  num(v[2]) + " after " + num(entries.back().omega_rad_s) + ")");
    e.speed_m_s = v[0];
    e.mu_rad = deg_to_rad(v[1]);
    e.omega_rad_s = v[2];
    e.value = std::polar(v[3], deg_to_rad(v[4]));
    entries.push_back(e);
  }
  if (!header) throw Error(where + ": empty RAO table (no header)");
  if (entries.empty()) throw Error(where + ": RAO table has no rows");
  return from_entries(entries, where);
}

void RaoTable::write_csv(const std::filesystem::path& path) const {
  AtomicFile f(path);
  auto& o = f.stream();
  o.precision(10);
  o << "dof,speed_m_s,heading_deg,omega_rad_s,amplitude,phase_deg\n";
  for (const auto& e : entries()) {
    o << dof_name(e.dof) << ',' << e.speed_m_s << ',' << rad_to_deg(e.mu_rad) << ','
      << e.omega_rad_s << ',' << std::abs(e.value) << ',' << rad_to_deg(std::arg(e.value)) << '\n';
  }
  f.commit();
}

RaoTable RaoTable::read_wamit4(const std::filesystem::path& path, double ulen_m, double speed) {
  const std::string where = path.string();
  if (!(ulen_m > 0.0 && std::isfinite(ulen_m)))
    throw Error(where + ": ULEN must be a positive length, got " + num(ulen_m));
  std::istringstream in(read_file(path));
  std::string line;
  std::vector<Entry> entries;
  int lineno = 0;
  while (std::getline(in, line)) {
    ++lineno;
    std::istringstream ls(line);
    double per, beta, mod, pha, re, im;
    int dof;
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    if (!(ls >> per >> beta >> dof >> mod >> pha >> re >> im))
      throw Error(where + ":" + std::to_string(lineno) +
                  ": expected 'PER BETA I MOD PHA RE IM' (WAMIT .4)");
    if (dof < 1 || dof > 6)
      throw Error(where + ":" + std::to_string(lineno) + ": I: mode index must be 1..6, got " +
                  std::to_string(dof));
    if (per <= 0.0) continue;  // zero / infinite frequency rows
    Entry e{};
    e.dof = static_cast<Dof>(dof - 1);
    e.speed_m_s = speed;
    e.mu_rad = deg_to_rad(beta);
    e.omega_rad_s = kTwoPi / per;
    // WAMIT: ξ̄ = ξ/(A/L^n), n = 0 for translations, 1 for rotations → rotations ξ = ξ̄ A/L
    const double scale = dof >= 4 ? 1.0 / ulen_m : 1.0;
    e.value = std::complex<double>(re, im) * scale;
    entries.push_back(e);
  }
  if (entries.empty()) throw Error(where + ": no RAO rows (WAMIT .4)");
  return from_entries(entries, where);
}

}  // namespace seaway::buoyancy
