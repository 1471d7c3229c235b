// eiha: the headless command-line tool of EIHA Workbench.

#include <algorithm>
#include <cstdio>
#include <iostream>
#include <string>
#include <vector>

#include "app/cli/command.h"
#include "app/runtime/runtime_info.h"

namespace eiha::cli {

std::vector<Command>& commands() {
  static std::vector<Command> all;
  return all;
}

CommandRegistration::CommandRegistration(Command command) {
  auto& all = commands();
  all.push_back(std::move(command));
  std::sort(all.begin(), all.end(), [](const Command& a, const Command& b) { return a.name < b.name; });
}

namespace {

void printHelp(std::ostream& out) {
  out << "Usage: eiha <command> [options]\n"
         "       eiha <command> --help\n\n"
         "Headless tool of EIHA Workbench: run simulated or real turn-taking trials with the\n"
         "Extended Interaction History Architecture, the paper's experiment, and the study database.\n\n"
         "Commands:\n";
  for (const auto& command : commands()) {
    out << "  " << command.name << std::string(command.name.size() < 16 ? 16 - command.name.size() : 1, ' ')
        << command.summary << "\n";
  }
  out << "\nOptions:\n"
         "  -h, --help      show this help\n"
         "  -V, --version   show the version\n";
}

}  // namespace
}  // namespace eiha::cli

int main(int argc, char** argv) {
  using namespace eiha::cli;
  std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty()) {
    printHelp(std::cerr);
    return 2;
  }
  const std::string& first = args.front();
  if (first == "-h" || first == "--help" || first == "help") {
    printHelp(std::cout);
    return 0;
  }
  if (first == "-V" || first == "--version") {
    std::cout << eiha::app::versionLine("eiha") << "\n";
    return 0;
  }
  for (const auto& command : commands()) {
    if (command.name == first) {
      try {
        return command.run(std::vector<std::string>(args.begin() + 1, args.end()));
      } catch (const std::exception& error) {
        std::cerr << "eiha " << first << ": " << error.what() << "\n";
        return 1;
      }
    }
  }
  std::cerr << "eiha: unknown command '" << first << "' (see eiha --help)\n";
  return 2;
}
