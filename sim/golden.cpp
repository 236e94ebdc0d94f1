#include "sim/golden.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "core/atomic_file.h"
#include "core/error.h"

namespace seaway::sim {

const std::vector<double>* Channels::find(const std::string& name) const {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return &values[i];
  return nullptr;
}

Channels read_channels_csv(const std::filesystem::path& file) {
  const std::string where = file.string();
  const std::string text = read_file(file);
  std::istringstream in(text);
  std::string line;
  Channels c;
  if (!std::getline(in, line) || line.empty()) throw Error(where + ": empty file (no CSV header)");
  {
    std::stringstream h(line);
    std::string name;
    while (std::getline(h, name, ',')) c.names.push_back(name);
  }
  if (c.names.empty() || c.names[0] != "time_s")
    throw Error(where + ": line 1: the first column must be time_s");
  c.values.resize(c.names.size());
  std::size_t lineno = 1;
  while (std::getline(in, line)) {
    ++lineno;
    if (line.empty()) continue;
    std::size_t col = 0;
    const char* p = line.data();
    const char* end = line.data() + line.size();
    while (true) {
      double x = 0.0;
      const auto r = std::from_chars(p, end, x);
      if (r.ec != std::errc() || col >= c.names.size())
        throw Error(where + ": line " + std::to_string(lineno) + ": expected " +
                    std::to_string(c.names.size()) + " numbers");
      c.values[col++].push_back(x);
      p = r.ptr;
      if (p == end) break;
      if (*p != ',')
        throw Error(where + ": line " + std::to_string(lineno) + ": expected ',' after a number");
      ++p;
    }
    if (col != c.names.size())
      throw Error(where + ": line " + std::to_string(lineno) + ": expected " +
                  std::to_string(c.names.size()) + " numbers, got " + std::to_string(col));
  }
  return c;
}

std::string channels_csv(const Channels& c) {
  std::string s;
  for (std::size_t i = 0; i < c.names.size(); ++i) s += (i ? "," : "") + c.names[i];
  s += '\n';
  char buf[32];
  for (std::size_t r = 0; r < c.rows(); ++r) {
    for (std::size_t i = 0; i < c.values.size(); ++i) {
      if (i) s += ',';
      const auto res = std::to_chars(buf, buf + sizeof buf, c.values[i][r]);
      s.append(buf, res.ptr);
    }
    s += '\n';
  }
  return s;
}

std::vector<ChannelDiff> compare_channels(const Channels& golden, const Channels& run,
                                          const std::vector<std::string>& names,
                                          const std::string& where) {
  const std::size_t n = golden.rows();
  if (n == 0) throw Error(where + ": the golden file has no rows");
  if (run.rows() != n)
    throw Error(where + ": the golden file has " + std::to_string(n) + " rows, the run " +
                std::to_string(run.rows()) +
                " (duration or recording interval changed? update it with --update-golden)");
  const std::vector<double>& tg = golden.values[0];
  const std::vector<double>& tr = run.values[0];
  for (std::size_t k = 0; k < n; ++k)
    if (!(std::abs(tg[k] - tr[k]) <= 1e-9))
      throw Error(where + ": row " + std::to_string(k + 1) + ": the golden file is at t = " +
                  std::to_string(tg[k]) + " s, the run at t = " + std::to_string(tr[k]) + " s");
  std::vector<ChannelDiff> out;
  for (const auto& name : names) {
    const std::vector<double>* g = golden.find(name);
    const std::vector<double>* x = run.find(name);
    if (!g) throw Error(where + ": no column '" + name + "' in the golden file");
    if (!x) throw Error(where + ": the run recorded no channel '" + name + "'");
    ChannelDiff d;
    d.name = name;
    double sq = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      const double e = (*x)[k] - (*g)[k];
      sq += e * e;  // NaN propagates: a NaN channel fails any tolerance
      d.linf = std::isnan(e) || std::isnan(d.linf) ? std::nan("") : std::max(d.linf, std::abs(e));
    }
    d.l2 = std::sqrt(sq / static_cast<double>(n));  // RMS difference
    out.push_back(d);
  }
  return out;
}

}  // namespace seaway::sim
