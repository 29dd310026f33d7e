#pragma once
/// \file
/// Command-line arguments of one subcommand: positionals, `--name value` options and
/// `--flag` switches, checked against what the subcommand accepts.

#include <array>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

namespace soilfabric::cli {

/// What a subcommand accepts.
struct ArgumentSpec {
  std::string command;                  ///< e.g. "gsd", for messages.
  std::set<std::string> value_options;  ///< e.g. {"--out", "--csv"}.
  std::set<std::string> flags;          ///< e.g. {"--json"}.
  std::size_t max_positionals = 1;
};

class Arguments {
 public:
  /// Parses `args` (without the program and subcommand names). Throws InputError naming
  /// an unknown option, a missing value or too many positionals.
  Arguments(const std::vector<std::string>& args, const ArgumentSpec& spec);

  const std::vector<std::string>& positionals() const { return positionals_; }
  std::optional<std::string> value(const std::string& option) const;
  /// The value of a required option; throws InputError naming it if absent.
  std::string required(const std::string& option) const;
  bool flag(const std::string& name) const { return flags_.count(name) != 0; }

  /// The number given for `option`, or nullopt when absent. Throws InputError naming the
  /// option with `allowed` if it is not a finite number >= min (> min if `min_open`).
  std::optional<double> number(const std::string& option, double min, bool min_open,
                               const std::string& allowed) const;
  /// Three comma-separated numbers "x,y,z" for `option`, or nullopt when absent. Throws
  /// InputError naming the option otherwise.
  std::optional<std::array<double, 3>> triple(const std::string& option) const;
  /// "on" or "off" for `option`, `fallback` when absent. Throws InputError otherwise.
  bool onOff(const std::string& option, bool fallback) const;

 private:
  std::string command_;
  std::vector<std::string> positionals_;
  std::map<std::string, std::string> values_;
  std::set<std::string> flags_;
};

}  // namespace soilfabric::cli
