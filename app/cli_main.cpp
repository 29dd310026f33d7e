// soilfabric-cli: the headless front end. Needs no display; every stage is a subcommand.
// Exit codes: 0 success, 1 a run that failed, 2 bad input.

#include <cstdio>
#include <cstring>
#include <exception>
#include <new>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "common/error.hpp"
#include "common/version.hpp"
#include "render_info.hpp"

namespace {

constexpr int kExitFailure = 1;
constexpr int kExitBadInput = 2;

void printUsage(std::FILE* to) {
  std::fprintf(to, "usage: soilfabric-cli COMMAND [ARGS] (COMMAND --help for details)\n\n");
  std::fprintf(to, "SoilFabric %s: primary fabric of granular soils, headless.\n\n",
               soilfabric::kVersion);
  std::fprintf(to, "commands:\n");
  for (const auto& c : soilfabric::cli::commands())
    std::fprintf(to, "  %-10s %s\n", c.name, c.summary);
  std::fprintf(to,
               "\noptions:\n  --help     this text\n  --version  program and library versions\n");
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    printUsage(stdout);
    return args.empty() ? kExitBadInput : 0;
  }
  if (args[0] == "--version") {
    std::printf("soilfabric-cli %s (VTK %s)\n", soilfabric::kVersion,
                soilfabric::render::vtkVersion().c_str());
    return 0;
  }
  for (const auto& command : soilfabric::cli::commands()) {
    if (args[0] != command.name) continue;
    const std::vector<std::string> rest(args.begin() + 1, args.end());
    for (const std::string& a : rest) {
      if (a == "--help" || a == "-h") {
        std::fputs(command.help, stdout);
        return 0;
      }
    }
    try {
      return command.run(rest);
    } catch (const soilfabric::InputError& e) {
      std::fprintf(stderr, "soilfabric-cli %s: error: %s\n", command.name, e.what());
      return kExitBadInput;
    } catch (const std::bad_alloc&) {
      std::fprintf(stderr,
                   "soilfabric-cli %s: failed: out of memory (the specimen needs more than this "
                   "machine or its limits allow; docs/benchmarks.md gives the bytes per "
                   "particle); a file being written is not left under its final name\n",
                   command.name);
      return kExitFailure;
    } catch (const std::exception& e) {
      std::fprintf(stderr, "soilfabric-cli %s: failed: %s\n", command.name, e.what());
      return kExitFailure;
    }
  }
  std::fprintf(stderr, "soilfabric-cli: error: unknown command \"%s\"\n", args[0].c_str());
  printUsage(stderr);
  return kExitBadInput;
}
