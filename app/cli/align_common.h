#pragma once

#include <functional>
#include <string>

#include "app/cli/arg_parser.h"
#include "core/align/align_surveys.h"

namespace rivage::cli {

// The options `align` and `align-eval` share (--step-s, --window-m, --window-deg, --model,
// --weights, --layer, --threads, --no-cache, --cache-dir).
void AddAlignOptions(ArgParser* args);
// The options given (the method is left to the caller); SLAM runs as rivage-cli-slam.
align::AlignOptions AlignOptionsFrom(const ArgParser& args);

// Runs `rivage-cli-slam SURVEY --out SURVEY/slam` as a child process: rivage-cli links no
// Ceres (docs/architecture.md), and a child's crash cannot take the alignment with it.
align::SlamRunner ChildProcessSlamRunner();

// report.json of one alignment (keys in docs/alignment.md).
std::string AlignReportJson(const align::AlignResult& result, const align::AlignOptions& options,
                            const std::string& a_dir, const std::string& b_dir);

// Writes alignment.csv, matrix.png, matrix.csv, path.csv and report.json into dir: a new
// folder appears whole (written as DIR.partial-PID, then renamed); in an existing one each
// file is replaced whole.
void WriteAlignOutputs(const std::string& dir, const align::AlignResult& result,
                       const align::AlignOptions& options, const std::string& a_dir,
                       const std::string& b_dir);

// Writes files into `dir` whole in the sense above: fn(folder) writes them into folder.
void WriteFolderWhole(const std::string& dir, const std::function<void(const std::string&)>& fn);

}  // namespace rivage::cli
