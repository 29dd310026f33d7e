#include "scene/json_fields.hpp"

#include <cmath>

#include "common/error.hpp"
#include "common/number_format.hpp"

namespace soilfabric {

bool NumberRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = min_open ? v > min : v >= min;
  const bool below = max_open ? v < max : v <= max;
  return above && below;
}

std::string NumberRange::describe() const {
  const bool bounded_below = min > -1e308;
  const bool bounded_above = max < 1e308;
  if (bounded_below && bounded_above) {
    return std::string("in ") + (min_open ? "(" : "[") + formatShort(min) + ", " +
           formatShort(max) + (max_open ? ")" : "]");
  }
  if (bounded_below) return (min_open ? "> " : ">= ") + formatShort(min);
  if (bounded_above) return (max_open ? "< " : "<= ") + formatShort(max);
  return "any finite number";
}

std::string jsonTypeName(const nlohmann::json& value) {
  switch (value.type()) {
    case nlohmann::json::value_t::null:
      return "null";
    case nlohmann::json::value_t::object:
      return "an object";
    case nlohmann::json::value_t::array:
      return "an array";
    case nlohmann::json::value_t::string:
      return "a string";
    case nlohmann::json::value_t::boolean:
      return "a boolean";
    case nlohmann::json::value_t::number_integer:
    case nlohmann::json::value_t::number_unsigned:
    case nlohmann::json::value_t::number_float:
      return "a number";
    default:
      return "an unsupported value";
  }
}

std::string describeJson(const nlohmann::json& value) {
  std::string text = value.dump();
  if (text.size() > 60) text = text.substr(0, 57) + "...";
  return text;
}

JsonFields::JsonFields(const nlohmann::json& object, std::string path)
    : object_(object), path_(std::move(path)) {
  if (!object_.is_object()) {
    throw InputError::field(path_.empty() ? "scene" : path_, describeJson(object_),
                            "must be a JSON object, not " + jsonTypeName(object_));
  }
}

std::string JsonFields::path(std::string_view key) const {
  return path_.empty() ? std::string(key) : path_ + "." + std::string(key);
}

bool JsonFields::has(std::string_view key) const { return object_.contains(key); }

const nlohmann::json* JsonFields::member(std::string_view key) {
  read_.emplace(key);
  auto it = object_.find(key);
  return it == object_.end() ? nullptr : &*it;
}

namespace {
double readNumber(const nlohmann::json& v, const std::string& where, NumberRange range,
                  std::string_view unit) {
  const std::string allowed_text =
      "must be a number " + range.describe() + (unit.empty() ? "" : " " + std::string(unit));
  if (!v.is_number()) {
    throw InputError::field(where, describeJson(v), allowed_text + ", not " + jsonTypeName(v));
  }
  const double x = v.get<double>();
  if (!range.contains(x)) throw InputError::field(where, describeJson(v), allowed_text);
  return x;
}
}  // namespace

double JsonFields::number(std::string_view key, double fallback, NumberRange range,
                          std::string_view unit) {
  const nlohmann::json* v = member(key);
  if (v == nullptr) return fallback;
  return readNumber(*v, path(key), range, unit);
}

std::optional<double> JsonFields::optionalNumber(std::string_view key, NumberRange range,
                                                 std::string_view unit) {
  const nlohmann::json* v = member(key);
  if (v == nullptr || v->is_null()) return std::nullopt;
  return readNumber(*v, path(key), range, unit);
}

std::int64_t JsonFields::integer(std::string_view key, std::int64_t fallback, std::int64_t min,
                                 std::int64_t max) {
  const nlohmann::json* v = member(key);
  if (v == nullptr) return fallback;
  const std::string allowed =
      "must be an integer in " + std::to_string(min) + ".." + std::to_string(max);
  // Accept 20.0 as 20 (JSON writers differ), but not 20.5.
  if (!v->is_number() ||
      (v->is_number_float() && std::floor(v->get<double>()) != v->get<double>())) {
    throw InputError::field(path(key), describeJson(*v), allowed);
  }
  const double as_double = v->get<double>();
  if (as_double < static_cast<double>(min) || as_double > static_cast<double>(max)) {
    throw InputError::field(path(key), describeJson(*v), allowed);
  }
  return v->is_number_unsigned() ? static_cast<std::int64_t>(v->get<std::uint64_t>())
                                 : static_cast<std::int64_t>(as_double);
}

bool JsonFields::boolean(std::string_view key, bool fallback) {
  const nlohmann::json* v = member(key);
  if (v == nullptr) return fallback;
  if (!v->is_boolean()) {
    throw InputError::field(path(key), describeJson(*v),
                            "must be true or false, not " + jsonTypeName(*v));
  }
  return v->get<bool>();
}

std::string JsonFields::choice(std::string_view key, std::string_view fallback,
                               std::initializer_list<std::string_view> allowed) {
  const nlohmann::json* v = member(key);
  if (v == nullptr) return std::string(fallback);
  std::string list;
  for (std::string_view a : allowed) list += (list.empty() ? "\"" : ", \"") + std::string(a) + "\"";
  if (v->is_string()) {
    const std::string s = v->get<std::string>();
    for (std::string_view a : allowed) {
      if (s == a) return s;
    }
  }
  throw InputError::field(path(key), describeJson(*v), "must be one of " + list);
}

std::array<double, 3> readTriple(const nlohmann::json& value, const std::string& where,
                                 std::string_view unit) {
  const std::string allowed =
      "must be an array of 3 finite numbers" + (unit.empty() ? "" : " in " + std::string(unit));
  if (!value.is_array() || value.size() != 3) {
    throw InputError::field(where, describeJson(value), allowed);
  }
  std::array<double, 3> out{};
  for (std::size_t i = 0; i < 3; ++i) {
    const nlohmann::json& c = value[i];
    if (!c.is_number() || !std::isfinite(c.get<double>())) {
      throw InputError::field(where + "[" + std::to_string(i) + "]", describeJson(c), allowed);
    }
    out[i] = c.get<double>();
  }
  return out;
}

std::array<double, 3> JsonFields::vector3(std::string_view key,
                                          const std::array<double, 3>& fallback,
                                          std::string_view unit) {
  const nlohmann::json* v = member(key);
  return v == nullptr ? fallback : readTriple(*v, path(key), unit);
}

void JsonFields::rejectUnknownKeys() const {
  for (auto it = object_.begin(); it != object_.end(); ++it) {
    if (read_.count(it.key()) == 0) {
      std::string known;
      for (const std::string& k : read_) known += (known.empty() ? "" : ", ") + k;
      throw InputError::field(path(it.key()), describeJson(it.value()),
                              "unknown key; allowed keys here: " + known);
    }
  }
}

}  // namespace soilfabric
