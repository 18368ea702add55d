#pragma once

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "core/util/error.h"

namespace rivage::cli {

// A bad value on the command line (exit code kExitUsage, not kExitFailure).
class UsageError : public Error {
 public:
  explicit UsageError(const std::string& message) : Error(message) {}
};

// Declarative command-line parsing on CLI11: declare flags and options, then Parse(); read
// them with the range-checked getters. Unknown options and missing values are usage errors
// (exit code kExitUsage). CLI11 stays out of this header (its ~10k lines would cost every
// command's file), so commands keep this small interface.
class ArgParser {
 public:
  ArgParser(std::string command, std::string summary)
      : command_(std::move(command)), summary_(std::move(summary)) {}

  // A `repeated` positional (the last one only) takes every remaining argument.
  void AddPositional(const std::string& name, const std::string& help, bool required = true,
                     bool repeated = false);
  void AddFlag(const std::string& name, const std::string& help);
  void AddOption(const std::string& name, const std::string& value_name, const std::string& help,
                 const std::string& default_value = {});

  // Returns false on a usage error (message in error()) or when --help was asked (help()).
  bool Parse(int argc, char** argv);
  bool help_requested() const { return help_requested_; }
  const std::string& error() const { return error_; }
  std::string Usage() const;

  bool Flag(const std::string& name) const;
  bool Has(const std::string& name) const;
  std::string Get(const std::string& name) const;
  // Parse the option as a number in [min, max]: a malformed, non-finite or out-of-range value
  // throws UsageError naming the option and the range (never a silent wrap modulo 2^32).
  double GetDouble(const std::string& name, double min = std::numeric_limits<double>::lowest(),
                   double max = std::numeric_limits<double>::max()) const;
  int GetInt(const std::string& name, int min = std::numeric_limits<int>::min(),
             int max = std::numeric_limits<int>::max()) const;
  long long GetInt64(const std::string& name, long long min, long long max) const;
  const std::vector<std::string>& positional() const { return positional_values_; }

 private:
  struct Option {
    std::string value_name;
    std::string help;
    std::string default_value;
    bool is_flag = false;
  };
  struct Positional {
    std::string name;
    std::string help;
    bool required;
    bool repeated;
  };
  std::string command_;
  std::string summary_;
  std::vector<std::string> option_order_;
  std::map<std::string, Option> options_;
  std::vector<Positional> positionals_;
  std::map<std::string, std::string> values_;
  std::vector<std::string> positional_values_;
  bool help_requested_ = false;
  std::string error_;
};

// Exit codes shared by every subcommand (documented in README).
inline constexpr int kExitOk = 0;
inline constexpr int kExitInputProblems = 1;  // ran, but some input was rejected
inline constexpr int kExitUsage = 2;          // bad command line
inline constexpr int kExitFailure = 3;        // could not do the work (unreadable input, ...)
inline constexpr int kExitCancelled = 4;

// Checks options filled from the command line: their Check()'s rivage::Error is a usage error.
template <typename Options>
void CheckOptions(const Options& options) {
  try {
    options.Check();
  } catch (const UsageError&) {
    throw;
  } catch (const Error& e) {
    throw UsageError(e.what());
  }
}

// Standard handling of Parse(): prints help or the usage error; returns -1 to continue.
int HandleParse(ArgParser& parser, int argc, char** argv);

// Runs one subcommand, turning its exceptions into a message on stderr and an exit code
// (Cancelled: kExitCancelled, UsageError: kExitUsage, any other: kExitFailure). Installs the
// SIGINT/SIGTERM handlers first (app/cli/interrupt.h).
int RunGuarded(const char* name, int (*run)(int, char**), int argc, char** argv);

}  // namespace rivage::cli
