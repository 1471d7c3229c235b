#pragma once

#include <functional>
#include <string>
#include <vector>

namespace eiha::cli {

/// One subcommand of the `eiha` tool. Each lives in its own cmd_*.cpp and
/// registers itself with a static CommandRegistration.
struct Command {
  std::string name;     ///< the word after `eiha`
  std::string summary;  ///< one line for `eiha --help`
  /// Runs with the arguments after the subcommand name; returns the exit code.
  std::function<int(const std::vector<std::string>& args)> run;
};

/// All registered subcommands, sorted by name.
std::vector<Command>& commands();

/// Registers a command at static-initialisation time.
struct CommandRegistration {
  explicit CommandRegistration(Command command);
};

}  // namespace eiha::cli
