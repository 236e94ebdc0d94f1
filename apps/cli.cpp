#include "apps/cli.h"

#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <set>
#include <sstream>

#include "core/error.h"

namespace seaway::apps {

ArgParser::ArgParser(std::string command, std::string synopsis, std::string description)
    : command_(std::move(command)),
      synopsis_(std::move(synopsis)),
      description_(std::move(description)) {}

ArgParser& ArgParser::option(const std::string& name, const std::string& meta,
                             const std::string& help, std::optional<std::string> fallback) {
  order_.push_back(name);
  opts_[name] = Opt{meta, help, false, std::move(fallback)};
  return *this;
}

ArgParser& ArgParser::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  opts_[name] = Opt{"", help, true, std::nullopt};
  return *this;
}

ArgParser& ArgParser::positional(const std::string& meta, const std::string& help) {
  positional_meta_ = meta;
  positional_help_ = help;
  return *this;
}

bool ArgParser::parse(const std::vector<std::string>& args) {
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--help" || a == "-h") {
      std::fputs(help().c_str(), stdout);
      return false;
    }
    if (a.rfind("--", 0) == 0 && a.size() > 2) {
      std::string name = a.substr(2), value;
      bool inline_value = false;
      if (const auto eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      const auto it = opts_.find(name);
      if (it == opts_.end())
        throw UsageError(command_ + ": unknown option --" + name + " (see seaway " + command_ +
                         " --help)");
      if (values_.count(name)) throw UsageError(command_ + ": --" + name + " given twice");
      if (it->second.is_flag) {
        if (inline_value) throw UsageError(command_ + ": --" + name + " takes no value");
        values_[name] = "1";
      } else {
        if (!inline_value) {
          if (i + 1 >= args.size())
            throw UsageError(command_ + ": --" + name + " needs a value (" + it->second.meta + ")");
          value = args[++i];
        }
        values_[name] = value;
      }
    } else {
      if (positional_meta_.empty())
        throw UsageError(command_ + ": unexpected argument '" + a + "'");
      positionals_.push_back(a);
    }
  }
  return true;
}

bool ArgParser::given(const std::string& name) const { return values_.count(name) > 0; }

bool ArgParser::has(const std::string& name) const {
  if (given(name)) return true;
  const auto it = opts_.find(name);
  return it != opts_.end() && it->second.fallback.has_value();
}

bool ArgParser::flag_set(const std::string& name) const { return given(name); }

std::vector<std::string> ArgParser::given_args(const std::vector<std::string>& drop) const {
  std::vector<std::string> out;
  for (const std::string& name : order_) {
    const auto v = values_.find(name);
    if (v == values_.end() || std::find(drop.begin(), drop.end(), name) != drop.end()) continue;
    out.push_back(opts_.at(name).is_flag ? "--" + name : "--" + name + "=" + v->second);
  }
  return out;
}

std::string ArgParser::str(const std::string& name) const {
  if (const auto it = values_.find(name); it != values_.end()) return it->second;
  const auto o = opts_.find(name);
  if (o != opts_.end() && o->second.fallback) return *o->second.fallback;
  throw UsageError(command_ + ": --" + name + " is required");
}

double ArgParser::number(const std::string& name) const {
  return parse_number(str(name), "--" + name);
}

int ArgParser::integer(const std::string& name) const {
  const std::string s = str(name);
  std::size_t pos = 0;
  long v = 0;
  try {
    v = std::stol(s, &pos);
  } catch (...) {
    pos = 0;
  }
  if (pos != s.size() || s.empty() || v < -1000000000L || v > 1000000000L)
    throw UsageError(command_ + ": --" + name + ": expected an integer, got '" + s + "'");
  return static_cast<int>(v);
}

std::string ArgParser::help() const {
  std::ostringstream o;
  o << "usage: seaway " << command_ << " " << synopsis_ << "\n\n" << description_ << "\n";
  if (!positional_meta_.empty())
    o << "\n  " << positional_meta_ << "\n      " << positional_help_ << "\n";
  o << "\noptions:\n";
  for (const auto& name : order_) {
    const Opt& opt = opts_.at(name);
    std::string head = "  --" + name + (opt.is_flag ? "" : " " + opt.meta);
    o << head << "\n      " << opt.help;
    if (opt.fallback) o << " (default: " << *opt.fallback << ")";
    o << "\n";
  }
  o << "  --help\n      show this help\n";
  return o.str();
}

std::pair<int, int> parse_size(const std::string& text, const std::string& command, int min_px) {
  const auto x = text.find('x');
  auto bad = [&]() {
    return UsageError(command + ": --size: expected WIDTHxHEIGHT in pixels (" +
                      std::to_string(min_px) + " to 8192 each), got '" + text + "'");
  };
  if (x == std::string::npos || x == 0 || x + 1 >= text.size()) throw bad();
  auto num = [&](const std::string& s) {
    if (s.empty() || s.size() > 5 || s.find_first_not_of("0123456789") != std::string::npos)
      throw bad();
    const int v = std::stoi(s);
    if (v < min_px || v > 8192) throw bad();
    return v;
  };
  return {num(text.substr(0, x)), num(text.substr(x + 1))};
}

AntiAlias parse_antialias(const ArgParser& a, const std::string& command,
                          const std::string& default_mode) {
  AntiAlias aa;
  const int n = a.integer("msaa");
  if (n != 0 && n != 2 && n != 4 && n != 8)
    throw UsageError(command + ": --msaa: expected 0, 2, 4 or 8, got " + a.str("msaa"));
  std::string mode = a.given("aa") ? a.str("aa") : default_mode;
  if (!a.given("aa") && a.given("msaa")) mode = n == 0 ? "none" : "msaa";
  if (mode != "fxaa" && mode != "msaa" && mode != "none")
    throw UsageError(command + ": --aa: expected fxaa, msaa or none, got '" + mode + "'");
  if (a.given("aa") && a.given("msaa") && mode != "msaa" && n != 0)
    throw UsageError(command + ": --msaa " + a.str("msaa") +
                     " is the samples of --aa msaa, not of --aa " + mode);
  if (mode == "msaa") {
    if (n == 0) throw UsageError(command + ": --aa msaa needs --msaa 2, 4 or 8");
    aa.msaa = n;
  }
  aa.fxaa = mode == "fxaa";
  return aa;
}

double parse_number(const std::string& text, const std::string& what) {
  std::size_t pos = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &pos);
  } catch (...) {
    pos = 0;
  }
  if (pos != text.size() || text.empty())
    throw UsageError(what + ": expected a number, got '" + text + "'");
  if (!std::isfinite(v)) throw UsageError(what + ": must be finite, got '" + text + "'");
  return v;
}

namespace {
namespace fs = std::filesystem;
std::string dir_of(const std::string& path) {
  const fs::path p(path);
  return p.has_parent_path() ? p.parent_path().string() : std::string(".");
}
}  // namespace

void check_output_file(const std::string& path, const std::string& what) {
  if (path.empty()) throw Error(what + ": empty file name");
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(what + ": " + path + " is a directory, not a file");
  const std::string dir = dir_of(path);
  if (!fs::is_directory(dir, ec))
    throw Error(what + ": cannot write " + path + ": directory " + dir + " does not exist");
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw Error(what + ": cannot write " + path + ": directory " + dir + ": " +
                std::strerror(errno));
  if (fs::exists(path, ec) && ::access(path.c_str(), W_OK) != 0)
    throw Error(what + ": cannot write " + path + ": " + std::strerror(errno));
}

void check_output_dir(const std::string& path, const std::string& what) {
  if (path.empty()) throw Error(what + ": empty directory name");
  std::error_code ec;
  if (fs::exists(path, ec)) {
    if (!fs::is_directory(path, ec))
      throw Error(what + ": " + path + " exists and is not a directory");
    if (::access(path.c_str(), W_OK | X_OK) != 0)
      throw Error(what + ": cannot write into " + path + ": " + std::strerror(errno));
    return;
  }
  // not there yet: it is made when the results are written (make_output_dir), so a bad flag
  // found later leaves no empty directory behind; the nearest existing parent must take it
  fs::path up = fs::absolute(fs::path(path), ec).parent_path();
  while (!up.empty() && !fs::exists(up, ec) && up != up.root_path()) up = up.parent_path();
  if (up.empty()) up = ".";
  if (!fs::is_directory(up, ec))
    throw Error(what + ": cannot create directory " + path + ": " + up.string() +
                " is not a directory");
  if (::access(up.c_str(), W_OK | X_OK) != 0)
    throw Error(what + ": cannot create directory " + path + ": " + up.string() + ": " +
                std::strerror(errno));
}

void make_output_dir(const std::string& path, const std::string& what) {
  check_output_dir(path, what);
  std::error_code ec;
  fs::create_directories(path, ec);
  if (ec) throw Error(what + ": cannot create directory " + path + ": " + ec.message());
}

void check_output_png(const std::string& path, const std::string& what) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  if (ext != ".png")
    throw UsageError(what + ": " + path + ": only PNG is written; give a name ending in .png");
  check_output_file(path, what);
}

void check_input_file(const std::string& path, const std::string& what) {
  std::error_code ec;
  if (fs::is_directory(path, ec)) throw Error(what + ": " + path + " is a directory, not a file");
}

double normalise_degrees(double deg, const std::string& what) {
  double n = std::fmod(deg, 360.0);
  if (n < 0.0) n += 360.0;
  if (n >= 360.0) n = 0.0;  // fmod rounding of tiny negatives
  if (n != deg) {
    std::fprintf(stderr, "seaway: note: %s %g deg is taken as %g deg\n", what.c_str(), deg, n);
  }
  return n;
}

#ifndef SEAWAY_VERSION
#define SEAWAY_VERSION "unknown"
#endif
#if __has_include("git_commit.h")
#include "git_commit.h"
#endif
#ifndef SEAWAY_GIT_COMMIT
#define SEAWAY_GIT_COMMIT "unknown"
#endif

std::string version_string() {
  return std::string("seaway ") + SEAWAY_VERSION + " (git " + SEAWAY_GIT_COMMIT + ")";
}

std::vector<std::string> remove_stale_outputs(const std::filesystem::path& dir,
                                              const std::function<bool(const std::string&)>& ours,
                                              const std::vector<std::filesystem::path>& written,
                                              const std::string& what) {
  std::set<std::string> keep;
  for (const auto& w : written) keep.insert(w.filename().string());
  std::vector<std::string> removed;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(dir, ec)) {
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !ours(name) || keep.count(name)) continue;
    if (std::filesystem::remove(e.path(), ec)) removed.push_back(name);
  }
  std::sort(removed.begin(), removed.end());
  if (!removed.empty()) {
    std::string list;
    for (std::size_t i = 0; i < removed.size() && i < 8; ++i) list += (i ? ", " : "") + removed[i];
    if (removed.size() > 8) list += ", …";
    std::fprintf(stderr,
                 "seaway: note: %s: removed %zu stale file(s) of a previous run in %s: %s\n",
                 what.c_str(), removed.size(), dir.string().c_str(), list.c_str());
  }
  return removed;
}

}  // namespace seaway::apps
