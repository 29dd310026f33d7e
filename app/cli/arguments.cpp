#include "cli/arguments.hpp"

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

}  // namespace soilfabric::cli
