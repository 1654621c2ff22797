#pragma once
// Strict, typed reading of a TOML case file.
//
// Every key is read through one of the typed accessors below, which checks the type and the
// range, fills in the default, and records the value in the resolved case. finish() then
// rejects any key that nobody read, naming it. Models never see TOML: the config structs built
// with this reader are what they get.

#include <toml++/toml.h>

#include <array>
#include <limits>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <vector>

namespace freshflow::io {

/// The admissible range of a number; the message says it with the unit.
struct Limits {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Limits any() { return {}; }
  static Limits positive() { return {0.0, std::numeric_limits<double>::infinity(), true, false}; }
  static Limits non_negative() { return {0.0, std::numeric_limits<double>::infinity()}; }
  static Limits at_least(double lo) { return {lo, std::numeric_limits<double>::infinity()}; }
  static Limits between(double lo, double hi) { return {lo, hi}; }
  /// lo < x <= hi
  static Limits above_up_to(double lo, double hi) { return {lo, hi, true, false}; }

  bool admits(double x) const;
  std::string describe(const std::string& unit) const;
};

class CaseReader {
 public:
  explicit CaseReader(toml::table table);

  /// Reads a TOML file; an unreadable or malformed file is an InputError naming the file.
  static CaseReader from_file(const std::string& path);

  /// Parses case-file text; `source` names it in messages (the file, or "--set"). This is what
  /// from_file() does after reading the file, and what the fuzz target feeds (fuzz/).
  static CaseReader from_text(std::string_view text, const std::string& source);

  /// Applies `--set KEY=VALUE` (VALUE a TOML literal, else a string) before reading.
  void set_override(const std::string& assignment);

  double real(const std::string& key, double fallback, Limits limits, const std::string& unit);
  double real(const std::string& key, Limits limits, const std::string& unit);  // required
  std::optional<double> optional_real(const std::string& key, Limits limits,
                                      const std::string& unit);
  long integer(const std::string& key, long fallback, long lo, long hi);
  bool boolean(const std::string& key, bool fallback);
  std::string choice(const std::string& key, const std::string& fallback,
                     const std::vector<std::string>& options);
  std::string choice(const std::string& key, const std::vector<std::string>& options);  // required
  std::vector<double> real_list(const std::string& key, const std::vector<double>& fallback,
                                Limits limits, const std::string& unit);
  /// A list of pairs of numbers, `[[a, b], ...]` (e.g. size classes [d_min, d_max]), each
  /// number within `limits`.
  std::vector<std::array<double, 2>> real_pairs(const std::string& key,
                                                const std::vector<std::array<double, 2>>& fallback,
                                                Limits limits, const std::string& unit);

  /// Marks every key under a section as known without reading it (3D-only keys in 2D).
  void ignore(const std::string& key);

  bool has(const std::string& key) const;

  /// Marks `key` (a key, or a whole section) as belonging to `owner`, a law or geometry the
  /// case did not choose, e.g. `the rheology law "bingham", not the chosen "newtonian"`: an
  /// unread key there is accepted with a warning instead of being rejected.
  void set_aside(const std::string& key, const std::string& owner);

  /// Rejects the first key that was neither read nor set aside, naming it and the nearest
  /// known key; returns one warning per set-aside key the case holds ("KEY belongs to OWNER:
  /// ignored").
  std::vector<std::string> finish() const;

  /// The case with every default filled in, as TOML text.
  std::string resolved_text() const;

 private:
  const toml::node* find(const std::string& key) const;
  template <class T>
  void record(const std::string& key, T&& value);

  toml::table input_;
  toml::table resolved_;
  std::set<std::string> used_;
  std::map<std::string, std::string> set_aside_;  ///< key or section -> its owner
};

}  // namespace freshflow::io
