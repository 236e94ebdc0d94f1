#pragma once
// Command-line parsing shared by every subcommand: declared options with help text,
// `--name value` or `--name=value`, flags without a value, and --help. Bad usage throws
// UsageError (the CLI prints "seaway: error: …" and exits 2).
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace seaway::apps {

class ArgParser {
 public:
  ArgParser(std::string command, std::string synopsis, std::string description);

  /// An option taking a value; meta names the value in help ("M", "FILE").
  ArgParser& option(const std::string& name, const std::string& meta, const std::string& help,
                    std::optional<std::string> fallback = std::nullopt);
  /// A boolean flag.
  ArgParser& flag(const std::string& name, const std::string& help);
  /// Allows positional arguments (default: none), named in help.
  ArgParser& positional(const std::string& meta, const std::string& help);

  /// Parses args (without the command name). Returns false when --help was given (help has
  /// been printed to stdout).
  bool parse(const std::vector<std::string>& args);

  bool has(const std::string& name) const;    ///< given on the command line (or has a default)
  bool given(const std::string& name) const;  ///< given on the command line
  bool flag_set(const std::string& name) const;
  std::string str(const std::string& name) const;
  double number(const std::string& name) const;  ///< finite number or UsageError
  int integer(const std::string& name) const;
  const std::vector<std::string>& positionals() const { return positionals_; }
  /// The options and flags given, as `--name=value` / `--name` in declaration order, without
  /// those in drop (what a later run needs to parse the same request again).
  std::vector<std::string> given_args(const std::vector<std::string>& drop = {}) const;
  std::string help() const;
  const std::string& command() const { return command_; }

 private:
  struct Opt {
    std::string meta, help;
    bool is_flag = false;
    std::optional<std::string> fallback;
  };
  std::string command_, synopsis_, description_;
  std::vector<std::string> order_;
  std::map<std::string, Opt> opts_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positionals_;
  std::string positional_meta_, positional_help_;
};

/// Parses "WIDTHxHEIGHT" in pixels, each in [min_px, 8192]; throws UsageError
/// "<command>: --size: …" naming the accepted range.
std::pair<int, int> parse_size(const std::string& text, const std::string& command, int min_px);

/// Anti-aliasing from `--aa fxaa|msaa|none` and `--msaa N` (the samples of msaa: 2, 4 or 8;
/// given alone, `--msaa 0` means none and N > 0 msaa). default_mode when neither is given.
struct AntiAlias {
  int msaa = 0;       ///< MSAA samples (0: none)
  bool fxaa = false;  ///< the FXAA pass (render::Renderer) instead
};
AntiAlias parse_antialias(const ArgParser& a, const std::string& command,
                          const std::string& default_mode);

/// Parses a finite double; throws UsageError naming what (e.g. "--hs").
double parse_number(const std::string& text, const std::string& what);

/// Checks, before any computing, that the file `path` (given as option `what`, e.g. "run:
/// --junit") can be written: its directory exists and is writable, and path is not a
/// directory. Creates nothing. Throws Error (exit 1) with one line naming the path.
void check_output_file(const std::string& path, const std::string& what);

/// Removes from dir the files a previous run of the same command wrote there (names for which
/// ours() holds) that this run did not write (not in written, compared by file name), and says
/// so in one note on stderr naming them ("seaway: note: <what>: removed N stale file(s) of a
/// previous run in DIR: a, b, …"). A reused --out then holds this run's outputs only; files
/// that are not the command's own are never touched. Returns the names removed.
std::vector<std::string> remove_stale_outputs(const std::filesystem::path& dir,
                                              const std::function<bool(const std::string&)>& ours,
                                              const std::vector<std::filesystem::path>& written,
                                              const std::string& what);
/// The same for an output directory, without creating it (a later bad flag must leave no empty
/// directory, issue 28): an existing PATH must be a writable directory, else its nearest
/// existing parent must be. make_output_dir checks the same and then creates it (and its
/// parents), right before a command writes its first file.
void check_output_dir(const std::string& path, const std::string& what);
void make_output_dir(const std::string& path, const std::string& what);
/// check_output_file, and the name must end in .png (case-insensitive).
void check_output_png(const std::string& path, const std::string& what);
/// For an input file: throws Error "<what>: <path> is a directory, not a file" (a missing
/// file is left to the reader's "cannot read" message).
void check_input_file(const std::string& path, const std::string& what);

/// An angle in degrees brought into [0, 360). When it changed, a note naming `what` and both
/// values is printed on stderr ("rao: --heading 400 deg is taken as 40 deg").
double normalise_degrees(double deg, const std::string& what);

/// "seaway 0.1.0 (git 1a2b3c4)": the version and the git commit the binary was built from.
std::string version_string();

}  // namespace seaway::apps
