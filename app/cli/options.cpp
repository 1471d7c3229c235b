#include "app/cli/options.h"

#include <algorithm>
#include <cerrno>
#include <cstdlib>
#include <iostream>
#include <sstream>

#include "sessions/store_location.h"

namespace eiha::cli {

Options& Options::value(const std::string& name, const std::string& help, std::optional<std::string> defaultValue) {
  order_.push_back(name);
  specs_[name] = Spec{help, true, std::move(defaultValue)};
  return *this;
}

Options& Options::flag(const std::string& name, const std::string& help) {
  order_.push_back(name);
  specs_[name] = Spec{help, false, std::nullopt};
  return *this;
}

bool Options::parse(const std::vector<std::string>& args, const std::string& usageLine) {
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& arg = args[i];
    if (arg == "-h" || arg == "--help") {
      std::cout << helpText(usageLine);
      return false;
    }
    if (arg.rfind("--", 0) != 0 || arg.size() == 2) {
      positional_.push_back(arg);
      continue;
    }
    std::string name = arg.substr(2);
    std::optional<std::string> inlineValue;
    if (auto eq = name.find('='); eq != std::string::npos) {
      inlineValue = name.substr(eq + 1);
      name = name.substr(0, eq);
    }
    auto spec = specs_.find(name);
    if (spec == specs_.end()) throw UsageError("unknown option --" + name + " (see --help)");
    if (!spec->second.takesValue) {
      if (inlineValue) throw UsageError("option --" + name + " takes no value");
      values_[name] = "1";
      continue;
    }
    if (inlineValue) {
      values_[name] = *inlineValue;
    } else {
      if (i + 1 >= args.size()) throw UsageError("option --" + name + " needs a value");
      values_[name] = args[++i];
    }
  }
  return true;
}

bool Options::has(const std::string& name) const { return values_.count(name) > 0; }

std::optional<std::string> Options::optional(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  if (auto spec = specs_.find(name); spec != specs_.end()) return spec->second.defaultValue;
  return std::nullopt;
}

std::string Options::get(const std::string& name) const {
  auto v = optional(name);
  if (!v) throw UsageError("option --" + name + " is required");
  return *v;
}

int Options::getInt(const std::string& name) const {
  const std::string text = get(name);
  char* end = nullptr;
  errno = 0;
  long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || v < -2147483647L || v > 2147483647L)
    throw UsageError("option --" + name + ": '" + text + "' is not a whole number");
  return static_cast<int>(v);
}

double Options::getDouble(const std::string& name) const {
  const std::string text = get(name);
  char* end = nullptr;
  errno = 0;
  double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || errno != 0) throw UsageError("option --" + name + ": '" + text + "' is not a number");
  return v;
}

std::string Options::helpText(const std::string& usageLine) const {
  std::ostringstream out;
  out << (usageLine.rfind("Usage:", 0) == 0 ? "" : "Usage: ") << usageLine << "\n\nOptions:\n";
  for (const auto& name : order_) {
    const Spec& spec = specs_.at(name);
    std::string left = "  --" + name + (spec.takesValue ? " VALUE" : "");
    out << left << std::string(left.size() < 28 ? 28 - left.size() : 1, ' ') << spec.help;
    if (spec.defaultValue && !spec.defaultValue->empty()) out << " (default: " << *spec.defaultValue << ")";
    out << "\n";
  }
  const std::string help = "  -h, --help";
  out << help << std::string(28 - help.size(), ' ') << "show this help\n";
  return out.str();
}

eiha::devices::PartnerProfile partnerProfileOption(const Options& options) {
  const std::string name = options.get("partner");
  if (auto profile = eiha::devices::parsePartnerProfile(name)) return *profile;
  throw UsageError("--partner must be teacher or naive (got '" + name + "')");
}

std::string databaseOption(const Options& options, const std::string& fallback, const std::string& name) {
  const std::optional<std::string> given = options.optional(name);
  if (!given) return fallback;
  try {
    sessions::StoreLocation::parse(*given);
  } catch (const std::invalid_argument& error) {
    throw UsageError("--" + name + ": " + error.what());
  }
  return *given;
}

uint64_t parseSeed(const std::string& text) {
  const bool digits = !text.empty() && text.size() <= 20 &&
                      std::all_of(text.begin(), text.end(), [](char c) { return c >= '0' && c <= '9'; });
  errno = 0;
  const unsigned long long value = digits ? std::strtoull(text.c_str(), nullptr, 10) : 0;
  if (!digits || errno == ERANGE) throw UsageError("--seed must be a whole number 0..18446744073709551615 (got '" + text + "')");
  return static_cast<uint64_t>(value);
}

std::string robotProfileOption(const Options& options) {
  const std::string name = options.get("robot");
  if (name != "icub" && name != "fast") throw UsageError("--robot must be icub or fast (got '" + name + "')");
  return name;
}

}  // namespace eiha::cli
