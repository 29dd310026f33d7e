#pragma once
/// \file
/// The subcommands of soilfabric-cli. Each takes its arguments (after the subcommand
/// name) and returns the exit code; input errors are thrown as InputError.

#include <string>
#include <vector>

namespace soilfabric::cli {

using Args = std::vector<std::string>;

int runAnalyseCommand(const Args& args);
int runCompactCommand(const Args& args);
int runExportCommand(const Args& args);
int runGsdCommand(const Args& args);
int runImportCommand(const Args& args);
int runPackCommand(const Args& args);
int runRunCommand(const Args& args);
int runSimulateCommand(const Args& args);
int runSnapshotCommand(const Args& args);
int runStudyCommand(const Args& args);

/// One row of the subcommand table.
struct Command {
  const char* name;
  const char* summary;
  const char* help;  ///< Full usage text for `--help`.
  int (*run)(const Args&);
};

/// All subcommands, in the order `--help` lists them.
const std::vector<Command>& commands();

}  // namespace soilfabric::cli
