#include "app/cli/arg_parser.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>

#include <CLI/CLI.hpp>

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
  std::vector<std::string> args(argv, argv + argc);
  for (const std::string& arg : args) {
    if (arg == "--") break;
    if (arg == "--help" || arg == "-h") {
      help_requested_ = true;
      return false;
    }
  }
  // CLI11 does the parsing (--name value, --name=value, flags, "--" before positionals); the
  // messages, the usage text and the range-checked getters stay this class's, so that every
  // command and its tests keep their words.
  CLI::App app(summary_, command_);
  app.set_help_flag();
  app.allow_extras();
  std::map<std::string, std::string> given;
  std::map<std::string, CLI::Option*> flags;
  for (const std::string& name : option_order_) {
    const Option& o = options_.at(name);
    if (o.is_flag) {
      flags[name] = app.add_flag("--" + name, o.help);
    } else {
      app.add_option("--" + name, given[name], o.help)
          ->type_name(o.value_name)
          ->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    }
  }
  app.add_option("positionals", positional_values_)
      ->expected(0, CLI::detail::expected_max_vector_size);
  try {
    std::reverse(args.begin(), args.end());  // CLI11 consumes from the back
    app.parse(args);
  } catch (const CLI::ArgumentMismatch& e) {
    // "--size: 1 required WxH missing": the option's value is missing.
    const std::string what = e.what();
    const std::string name = what.substr(0, what.find(':'));
    const auto it = options_.find(name.size() > 2 ? name.substr(2) : name);
    error_ = it == options_.end()
                 ? what
                 : "option " + name + " needs a value (" + it->second.value_name + ")";
    return false;
  } catch (const CLI::ParseError& e) {
    error_ = e.what();
    return false;
  }
  for (const std::string& extra : app.remaining()) {
    if (StartsWith(extra, "-") && extra.size() > 1 && !ParseDouble(extra)) {
      error_ = "unknown option " + extra.substr(0, extra.find('='));
      return false;
    }
    positional_values_.push_back(extra);
  }
  for (const auto& [name, flag] : flags) {
    if (flag->count() > 0) values_[name] = "1";
  }
  for (const auto& [name, value] : given) {
    if (app.get_option("--" + name)->count() > 0) values_[name] = value;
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
