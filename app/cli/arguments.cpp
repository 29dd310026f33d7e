#include "cli/arguments.hpp"

#include <cmath>
#include <cstdlib>

#include "common/error.hpp"

namespace soilfabric::cli {

Arguments::Arguments(const std::vector<std::string>& args, const ArgumentSpec& spec)
    : command_(spec.command) {
  const std::string see = "; see soilfabric-cli " + spec.command + " --help";
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.size() > 1 && a[0] == '-') {
      if (spec.flags.count(a) != 0) {
        flags_.insert(a);
      } else if (spec.value_options.count(a) != 0) {
        if (i + 1 >= args.size()) throw InputError::field(a, "(missing)", "needs a value" + see);
        values_[a] = args[++i];
      } else {
        throw InputError::field("option", a, "unknown for '" + spec.command + "'" + see);
      }
    } else {
      if (positionals_.size() >= spec.max_positionals) {
        throw InputError::field("argument", a, "unexpected for '" + spec.command + "'" + see);
      }
      positionals_.push_back(a);
    }
  }
}

std::optional<std::string> Arguments::value(const std::string& option) const {
  auto it = values_.find(option);
  if (it == values_.end()) return std::nullopt;
  return it->second;
}

std::string Arguments::required(const std::string& option) const {
  auto v = value(option);
  if (!v) throw InputError::field(option, "(missing)", "is required for '" + command_ + "'");
  return *v;
}

namespace {

// A whole string as a finite number, or nullopt.
std::optional<double> parseNumber(const std::string& text) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (end == text.c_str() || *end != '\0' || !std::isfinite(v)) return std::nullopt;
  return v;
}

}  // namespace

std::optional<double> Arguments::number(const std::string& option, double min, bool min_open,
                                        const std::string& allowed) const {
  const std::optional<std::string> text = value(option);
  if (!text) return std::nullopt;
  const std::optional<double> v = parseNumber(*text);
  if (!v || *v < min || (min_open && *v == min)) throw InputError::field(option, *text, allowed);
  return v;
}

std::optional<std::array<double, 3>> Arguments::triple(const std::string& option) const {
  const std::optional<std::string> text = value(option);
  if (!text) return std::nullopt;
  std::array<double, 3> v{};
  std::size_t start = 0;
  for (int k = 0; k < 3; ++k) {
    const std::size_t comma = text->find(',', start);
    if ((k < 2) != (comma != std::string::npos))
      throw InputError::field(option, *text, "must be three numbers x,y,z (m)");
    const std::optional<double> n = parseNumber(text->substr(start, comma - start));
    if (!n) throw InputError::field(option, *text, "must be three numbers x,y,z (m)");
    v[k] = *n;
    start = comma + 1;
  }
  return v;
}

bool Arguments::onOff(const std::string& option, bool fallback) const {
  const std::optional<std::string> text = value(option);
  if (!text) return fallback;
  if (*text == "on") return true;
  if (*text == "off") return false;
  throw InputError::field(option, *text, "must be on or off");
}

}  // namespace soilfabric::cli
