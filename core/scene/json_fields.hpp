#pragma once
/// \file
/// Typed, checked access to the members of one JSON object of the scene file. Every read
/// names the full key path in its error; keys never read are reported as unknown.

#include <array>
#include <cstdint>
#include <initializer_list>
#include <optional>
#include <set>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace soilfabric {

/// An allowed range for a number, with how to say it in a message.
struct NumberRange {
  double min = -1e308;
  double max = 1e308;
  bool min_open = false;  ///< true: value must be > min; false: >= min.
  bool max_open = false;  ///< true: value must be < max; false: <= max.

  static NumberRange positive() { return {0.0, 1e308, true, false}; }
  static NumberRange nonNegative() { return {0.0, 1e308, false, false}; }
  static NumberRange any() { return {}; }
  static NumberRange open(double lo, double hi) { return {lo, hi, true, true}; }
  static NumberRange closed(double lo, double hi) { return {lo, hi, false, false}; }

  bool contains(double v) const;
  /// "> 0", ">= 0", "in (0, 1)", "in [0, 1]", "any finite number".
  std::string describe() const;
};

/// Reader of one JSON object at a key path such as "contact.wall".
class JsonFields {
 public:
  /// Throws InputError if `object` is not a JSON object.
  JsonFields(const nlohmann::json& object, std::string path);

  /// Full path of a member, e.g. "contact.kn".
  std::string path(std::string_view key) const;
  bool has(std::string_view key) const;

  /// A finite number in `range`; `fallback` when absent. `unit` is shown in messages.
  double number(std::string_view key, double fallback, NumberRange range, std::string_view unit);
  /// As number(), but absent or null gives nullopt.
  std::optional<double> optionalNumber(std::string_view key, NumberRange range,
                                       std::string_view unit);
  /// An integer in [min, max].
  std::int64_t integer(std::string_view key, std::int64_t fallback, std::int64_t min,
                       std::int64_t max);
  bool boolean(std::string_view key, bool fallback);
  /// One of `allowed`.
  std::string choice(std::string_view key, std::string_view fallback,
                     std::initializer_list<std::string_view> allowed);
  /// An array of three finite numbers.
  std::array<double, 3> vector3(std::string_view key, const std::array<double, 3>& fallback,
                                std::string_view unit);
  /// The raw member, or nullptr when absent; marks it as read.
  const nlohmann::json* member(std::string_view key);

  /// Throws InputError naming the first key that was never read, with the allowed keys.
  void rejectUnknownKeys() const;

 private:
  const nlohmann::json& object_;
  std::string path_;
  std::set<std::string, std::less<>> read_;
};

/// `value` as three finite numbers; throws InputError naming `where` otherwise.
std::array<double, 3> readTriple(const nlohmann::json& value, const std::string& where,
                                 std::string_view unit);

/// Short text of a JSON value for messages (strings quoted, long values cut).
std::string describeJson(const nlohmann::json& value);

/// Name of a JSON value's type for messages: "a string", "an array", ...
std::string jsonTypeName(const nlohmann::json& value);

}  // namespace soilfabric
