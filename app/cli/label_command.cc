// rivage-cli label: alignment-quality labels from a script, each committed on its own.
#include <cstdio>
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "app/cli/arg_parser.h"
#include "app/cli/commands.h"
#include "core/labels/label_store.h"
#include "core/project/project.h"
#include "core/util/error.h"
#include "core/util/text.h"

namespace rivage::cli {
namespace {

// "COMPARISON PAIR precise|coarse|misaligned" -> a label; throws rivage::Error saying why not.
labels::Label ParseLabelLine(const std::string& line) {
  std::istringstream in(line);
  std::string c, k, q, extra;
  in >> c >> k >> q;
  if (q.empty() || (in >> extra)) {
    throw Error("expected 'COMPARISON PAIR precise|coarse|misaligned', got '" + line + "'");
  }
  const auto comparison = ParseInteger(c);
  const auto pair = ParseInteger(k);
  if (!comparison || *comparison <= 0) throw Error("comparison '" + c + "' is not an id");
  if (!pair || *pair < 0) throw Error("pair '" + k + "' is not an index (from 0)");
  if (!labels::ParseAlignmentQuality(q)) {
    throw Error("quality '" + q + "' is not precise, coarse or misaligned");
  }
  labels::Label label;
  label.kind = labels::LabelKind::kQuality;
  label.comparison = *comparison;
  label.pair = static_cast<int>(*pair);
  label.value = q;
  return label;
}

}  // namespace

int RunLabel(int argc, char** argv) {
  ArgParser args(
      "label P.rivage --stdin",
      "Stores alignment-quality labels read from stdin, one per line:\n"
      "  COMPARISON PAIR precise|coarse|misaligned\n"
      "(the comparison's id as `compare --json` prints it, the pair's index from 0). Each\n"
      "label is committed in its own transaction and acknowledged on stdout with\n"
      "`committed N` (N: labels in the project so far) only after the commit. A bad line\n"
      "is reported on stderr with its number and skipped (exit code 1 at the end).");
  args.AddPositional("P.rivage", "the project file");
  args.AddFlag("stdin", "read the labels from standard input");
  args.AddOption("author", "NAME", "who labels (default: $USER)");
  if (const int code = HandleParse(args, argc, argv); code >= 0) return code;
  if (!args.Flag("stdin")) {
    std::fprintf(stderr, "rivage-cli label: --stdin is required\n\n%s", args.Usage().c_str());
    return kExitUsage;
  }
  const char* user = std::getenv("USER");
  const std::string author = args.Has("author") ? args.Get("author") : (user ? user : "");
  project::Project project = project::Project::Open(args.positional()[0]);
  labels::LabelStore store(&project);
  int64_t total = store.CountLabels();
  int rejected = 0, line_number = 0;
  std::string line;
  while (std::getline(std::cin, line)) {
    ++line_number;
    const std::string_view text = Trim(line);
    if (text.empty() || text[0] == '#') continue;
    try {
      labels::Label label = ParseLabelLine(std::string(text));
      label.author = author;
      store.AddLabel(label);
      ++total;
      std::printf("committed %lld\n", static_cast<long long>(total));
      std::fflush(stdout);
    } catch (const Cancelled&) {
      throw;
    } catch (const Error& e) {
      ++rejected;
      std::fprintf(stderr, "rivage-cli label: line %d: %s (skipped)\n", line_number, e.what());
    }
  }
  if (rejected > 0) {
    std::fprintf(stderr, "rivage-cli label: %d line(s) rejected\n", rejected);
    return kExitInputProblems;
  }
  return kExitOk;
}

}  // namespace rivage::cli
