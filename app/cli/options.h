#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "devices/partner_model.h"

namespace eiha::cli {

/// Thrown for a bad command line; the message names the option and the value.
struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class Options;
/// The --partner value (teacher | naive); UsageError otherwise.
eiha::devices::PartnerProfile partnerProfileOption(const Options& options);
/// A seed 0..2^64-1 in decimal (trial seeds printed by `eiha experiment --csv` are full 64-bit);
/// UsageError naming the text otherwise.
uint64_t parseSeed(const std::string& text);
/// The --robot value (icub | fast); UsageError otherwise.
std::string robotProfileOption(const Options& options);
/// The help text of a --db option.
inline constexpr const char* kDatabaseHelp =
    "study database: FILE.sqlite or postgresql://user@host[:port]/dbname (password from ~/.pgpass or PGPASSWORD)";
/// The study database named by `--name` (sessions::StoreLocation checks it; UsageError
/// naming the URL when it is malformed), or `fallback` when the option is absent.
std::string databaseOption(const Options& options, const std::string& fallback, const std::string& name = "db");

/// Minimal `--name value` / `--flag` parser shared by the subcommands.
/// Declare the options, then parse(); unknown options are a UsageError.
class Options {
 public:
  /// Declares an option that takes a value (`--name VALUE` or `--name=VALUE`).
  Options& value(const std::string& name, const std::string& help, std::optional<std::string> defaultValue = {});
  /// Declares a flag without value.
  Options& flag(const std::string& name, const std::string& help);
  /// Parses; returns false when --help was asked for (help already printed to stdout).
  bool parse(const std::vector<std::string>& args, const std::string& usageLine);

  bool has(const std::string& name) const;
  std::string get(const std::string& name) const;  ///< value or default; UsageError when absent
  std::optional<std::string> optional(const std::string& name) const;
  int getInt(const std::string& name) const;        ///< UsageError naming the option when not an integer
  double getDouble(const std::string& name) const;  ///< UsageError naming the option when not a number
  const std::vector<std::string>& positional() const { return positional_; }
  std::string helpText(const std::string& usageLine) const;

 private:
  struct Spec {
    std::string help;
    bool takesValue = true;
    std::optional<std::string> defaultValue;
  };
  std::vector<std::string> order_;
  std::map<std::string, Spec> specs_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_;
};

}  // namespace eiha::cli
