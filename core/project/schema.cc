#include "core/project/schema.h"

#include "core/util/error.h"

namespace rivage::project {

void SchemaModule::Check() const {
  RIVAGE_CHECK(!name.empty(), "schema module: empty name");
  for (size_t i = 0; i < migrations.size(); ++i) {
    RIVAGE_CHECK(migrations[i].version == static_cast<int>(i) + 1,
                 "schema module '" + name + "': migration " + std::to_string(i + 1) +
                     " has version " + std::to_string(migrations[i].version) +
                     " (versions must be 1, 2, ... in order)");
  }
}

const SchemaModule& CoreSchema() {
  static const SchemaModule kCore{
      "core",
      {
          {1, "surveys, alignments, view sets, comparisons, pairs", R"sql(
CREATE TABLE surveys(
  id TEXT PRIMARY KEY,
  root TEXT NOT NULL,
  date TEXT NOT NULL,
  source TEXT NOT NULL,
  rows INTEGER NOT NULL,
  frames INTEGER NOT NULL,
  rejected INTEGER NOT NULL,
  images_found INTEGER NOT NULL,
  images_missing INTEGER NOT NULL,
  flagged INTEGER NOT NULL,
  warnings INTEGER NOT NULL,
  errors INTEGER NOT NULL,
  report_json TEXT NOT NULL,
  imported_at TEXT NOT NULL);
CREATE TABLE alignments(
  id INTEGER PRIMARY KEY,
  a TEXT NOT NULL REFERENCES surveys(id),
  b TEXT NOT NULL REFERENCES surveys(id),
  method TEXT NOT NULL,
  options_key TEXT NOT NULL,
  time_s REAL NOT NULL,
  created_at TEXT NOT NULL,
  UNIQUE(a, b, method, options_key));
CREATE TABLE alignment_matches(
  alignment INTEGER NOT NULL REFERENCES alignments(id) ON DELETE CASCADE,
  a_seq INTEGER NOT NULL,
  b_seq INTEGER NOT NULL,
  score REAL NOT NULL,
  PRIMARY KEY(alignment, a_seq)) WITHOUT ROWID;
CREATE TABLE viewsets(
  id INTEGER PRIMARY KEY,
  alignment INTEGER REFERENCES alignments(id),
  a TEXT NOT NULL REFERENCES surveys(id),
  b TEXT NOT NULL REFERENCES surveys(id),
  options_key TEXT NOT NULL,
  candidates INTEGER NOT NULL,
  coverage REAL NOT NULL,
  time_s REAL NOT NULL,
  created_at TEXT NOT NULL,
  UNIQUE(a, b, options_key));
CREATE TABLE viewset_pairs(
  viewset INTEGER NOT NULL REFERENCES viewsets(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  a_seq INTEGER NOT NULL,
  b_seq INTEGER NOT NULL,
  PRIMARY KEY(viewset, idx)) WITHOUT ROWID;
CREATE TABLE comparisons(
  id INTEGER PRIMARY KEY,
  a TEXT NOT NULL REFERENCES surveys(id),
  b TEXT NOT NULL REFERENCES surveys(id),
  method TEXT NOT NULL,
  options_key TEXT NOT NULL,
  status TEXT NOT NULL CHECK(status IN ('running', 'done', 'failed', 'cancelled')),
  alignment INTEGER REFERENCES alignments(id),
  viewset INTEGER REFERENCES viewsets(id),
  candidates INTEGER NOT NULL DEFAULT 0,
  selected INTEGER NOT NULL DEFAULT 0,
  registered INTEGER NOT NULL DEFAULT 0,
  reused INTEGER NOT NULL DEFAULT 0,
  coverage REAL NOT NULL DEFAULT 0,
  time_s REAL NOT NULL DEFAULT 0,
  error TEXT NOT NULL DEFAULT '',
  created_at TEXT NOT NULL,
  updated_at TEXT NOT NULL,
  UNIQUE(a, b, method, options_key));
CREATE TABLE pairs(
  comparison INTEGER NOT NULL REFERENCES comparisons(id) ON DELETE CASCADE,
  idx INTEGER NOT NULL,
  a_seq INTEGER NOT NULL,
  b_seq INTEGER NOT NULL,
  flow TEXT NOT NULL,
  warp TEXT NOT NULL,
  consistency TEXT NOT NULL,
  energy REAL NOT NULL,
  consistent_fraction REAL NOT NULL,
  quality TEXT NOT NULL CHECK(quality IN ('precise', 'coarse', 'misaligned')),
  key TEXT NOT NULL,
  time_s REAL NOT NULL,
  created_at TEXT NOT NULL,
  PRIMARY KEY(comparison, idx)) WITHOUT ROWID;
CREATE INDEX pairs_by_quality ON pairs(quality);
)sql"},
      }};
  return kCore;
}

}  // namespace rivage::project
