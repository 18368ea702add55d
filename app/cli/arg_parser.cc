#include "app/cli/arg_parser.h"

#include <cmath>
#include <cstdio>
#include <exception>

#include "app/cli/interrupt.h"

#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::cli {

void ArgParser::AddPositional(const std::string& name, const std::string& help, bool required,
                              bool repeated) {
  positionals_.push_back({name, help, required, repeated});
}

void ArgParser::AddFlag(const std::string& name, const std::string& help) {
  options_[name] = Option{"", help, "", true};
  option_order_.push_back(name);
}

void ArgParser::AddOption(const std::string& name, const std::string& value_name,
                          const std::string& help, const std::string& default_value) {
  options_[name] = Option{value_name, help, default_value, false};
  option_order_.push_back(name);
}

bool ArgParser::Parse(int argc, char** argv) {
  for (int i = 0; i < argc; ++i) {
    std::string arg = argv[i];
    if (arg == "--help" || arg == "-h") {
      help_requested_ = true;
      return false;
    }
    if (StartsWith(arg, "--") && arg.size() > 2) {
      std::string name = arg.substr(2), value;
      bool inline_value = false;
      if (const size_t eq = name.find('='); eq != std::string::npos) {
        value = name.substr(eq + 1);
        name = name.substr(0, eq);
        inline_value = true;
      }
      auto it = options_.find(name);
      if (it == options_.end()) {
        error_ = "unknown option --" + name;
        return false;
      }
      if (it->second.is_flag) {
        values_[name] = "1";
        continue;
      }
      if (!inline_value) {
        if (i + 1 >= argc) {
          error_ = "option --" + name + " needs a value (" + it->second.value_name + ")";
          return false;
        }
        value = argv[++i];
      }
      values_[name] = value;
      continue;
    }
    positional_values_.push_back(arg);
  }
  size_t required = 0;
  for (const auto& p : positionals_) required += p.required;
  if (positional_values_.size() < required) {
    error_ = "missing argument " + positionals_[positional_values_.size()].name;
    return false;
  }
  const bool repeated = !positionals_.empty() && positionals_.back().repeated;
  if (!repeated && positional_values_.size() > positionals_.size()) {
    error_ = "unexpected argument '" + positional_values_[positionals_.size()] + "'";
    return false;
  }
  return true;
}

std::string ArgParser::Usage() const {
  // The positionals are listed from their declarations, so only the command's name is kept.
  // A command of two words ("project info") keeps both: the name ends where its first
  // positional starts.
  const size_t end =
      positionals_.empty() ? std::string::npos : command_.find(" " + positionals_.front().name);
  std::string out = "usage: rivage-cli " +
                    command_.substr(0, end != std::string::npos ? end : command_.find(' '));
  for (const auto& p : positionals_) {
    const std::string name = p.name + (p.repeated ? "..." : "");
    out += p.required ? " " + name : " [" + name + "]";
  }
  if (!options_.empty()) out += " [options]";
  out += "\n\n" + summary_ + "\n";
  if (!positionals_.empty()) {
    out += "\narguments:\n";
    for (const auto& p : positionals_)
      out += StringPrintf("  %-24s %s\n", p.name.c_str(), p.help.c_str());
  }
  out += "\noptions:\n";
  for (const auto& name : option_order_) {
    const Option& o = options_.at(name);
    std::string left = "--" + name + (o.is_flag ? "" : " " + o.value_name);
    std::string help = o.help;
    if (!o.default_value.empty()) help += " (default " + o.default_value + ")";
    out += StringPrintf("  %-24s %s\n", left.c_str(), help.c_str());
  }
  out += StringPrintf("  %-24s %s\n", "--help", "show this help");
  return out;
}

bool ArgParser::Flag(const std::string& name) const { return values_.count(name) > 0; }
bool ArgParser::Has(const std::string& name) const { return values_.count(name) > 0; }

std::string ArgParser::Get(const std::string& name) const {
  if (auto it = values_.find(name); it != values_.end()) return it->second;
  if (auto it = options_.find(name); it != options_.end()) return it->second.default_value;
  return {};
}

double ArgParser::GetDouble(const std::string& name, double min, double max) const {
  const std::string text = Get(name);
  const auto v = ParseDouble(text);
  if (!v || !std::isfinite(*v))
    throw UsageError("option --" + name + ": '" + text + "' is not a number");
  if (*v < min || *v > max) {
    throw UsageError(StringPrintf("option --%s: %s is out of range [%g, %g]", name.c_str(),
                                  text.c_str(), min, max));
  }
  return *v;
}

long long ArgParser::GetInt64(const std::string& name, long long min, long long max) const {
  const std::string text = Get(name);
  const auto v = ParseInteger(text);
  if (!v) {
    // from_chars refuses values beyond 64 bits too: say so rather than "not an integer".
    const auto d = ParseDouble(text);
    const bool integral = d && std::isfinite(*d) && std::floor(*d) == *d;
    throw UsageError("option --" + name + ": '" + text + "' is " +
                     (integral ? StringPrintf("out of range [%lld, %lld]", min, max)
                               : std::string("not an integer")));
  }
  if (*v < min || *v > max) {
    throw UsageError(StringPrintf("option --%s: %s is out of range [%lld, %lld]", name.c_str(),
                                  text.c_str(), min, max));
  }
  return *v;
}

int ArgParser::GetInt(const std::string& name, int min, int max) const {
  return static_cast<int>(GetInt64(name, min, max));
}

int HandleParse(ArgParser& parser, int argc, char** argv) {
  if (parser.Parse(argc, argv)) return -1;
  if (parser.help_requested()) {
    std::fputs(parser.Usage().c_str(), stdout);
    return kExitOk;
  }
  std::fprintf(stderr, "rivage-cli: %s\n\n%s", parser.error().c_str(), parser.Usage().c_str());
  return kExitUsage;
}

int RunGuarded(const char* name, int (*run)(int, char**), int argc, char** argv) {
  InstallInterruptHandlers();
  try {
    return run(argc, argv);
  } catch (const UsageError& e) {
    std::fprintf(stderr, "rivage-cli %s: %s (see rivage-cli %s --help)\n", name, e.what(), name);
    return kExitUsage;
  } catch (const Cancelled&) {
    std::fprintf(stderr, "rivage-cli %s: cancelled\n", name);
    return kExitCancelled;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rivage-cli %s: error: %s\n", name, e.what());
    return kExitFailure;
  }
}

}  // namespace rivage::cli
