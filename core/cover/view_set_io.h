#pragma once

#include <string>

#include "core/cover/view_set.h"

namespace rivage::cover {

// The files of `rivage-cli viewset` (docs/data-formats.md, "View set"). Each is written
// whole or not at all (temporary file + rename).

// viewset.csv: the header `a_seq,b_seq`, then the selected pairs in A's order. It reads back
// with align::ReadAlignmentCsv (score 0).
void WriteViewSetCsv(const std::string& path, const ViewSet& view_set);

// shore.csv: `x,y,seen_by_a,seen_by_b,coverable,covered`, one row per shore cell (centres in
// local metres, flags 0/1), for display.
void WriteShoreCellsCsv(const std::string& path, const ViewSet& view_set);

// report.json: the surveys, `candidates`, `accepted`, `selected`, `coverage`, `time_s`,
// `rejected` (per reason), the cell counts, the shore sources and the options.
std::string ViewSetReportJson(const ViewSet& view_set, const ViewSetOptions& options,
                              const std::string& a_id, const std::string& b_id);

}  // namespace rivage::cover
