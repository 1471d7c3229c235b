// The help of every eiha command, as a user reads it: each command answers --help
// with exit code 0, its option descriptions start in one column (the -h line too),
// and no option shows an empty default.

#include <gtest/gtest.h>

#include <QRegularExpression>
#include <sstream>
#include <string>
#include <vector>

#include "tests/app/support_cluster.h"

using eiha::testing::runEiha;

namespace {

/// The command names listed by `eiha --help` (the lines under "Commands:").
std::vector<QString> commands() {
  const auto top = runEiha({"--help"});
  std::vector<QString> names;
  std::istringstream in(top.out);
  bool listing = false;
  for (std::string line; std::getline(in, line);) {
    if (line == "Commands:") {
      listing = true;
    } else if (listing && line.rfind("  ", 0) == 0) {
      names.push_back(QString::fromStdString(line.substr(2, line.find(' ', 2) - 2)));
    } else if (listing) {
      break;
    }
  }
  return names;
}

TEST(CliHelp, EveryCommandsOptionsLineUpAndShowNoEmptyDefault) {
  const std::vector<QString> names = commands();
  ASSERT_GE(names.size(), 15u);  // agreement ... trials
  for (const QString& name : names) {
    SCOPED_TRACE(name.toStdString());
    const auto help = runEiha({name, "--help"});
    EXPECT_EQ(help.exitCode, 0) << help.err;
    EXPECT_EQ(help.out.find("(default: )"), std::string::npos) << help.out;
    // Options: "  --name VALUE" (or "  -h, --help") padded to column 28, then the text.
    std::istringstream in(help.out);
    bool options = false;
    int lines = 0;
    for (std::string line; std::getline(in, line);) {
      if (line == "Options:") {
        options = true;
        continue;
      }
      if (!options || line.size() < 30 || line.rfind("  -", 0) != 0) continue;
      const std::string left = line.substr(0, 28);
      if (left.find_last_not_of(' ') + 2 > 28) continue;  // an option name longer than the column
      EXPECT_NE(line[28], ' ') << "description not at column 28: '" << line << "'";
      ++lines;
    }
    if (options) EXPECT_GE(lines, 1) << help.out;  // at least -h, --help (merge lists no options)
  }
}

}  // namespace
