#pragma once

#include <string>
#include <vector>

namespace rivage::sql {
class Database;
}

// Schema versions and migrations of the project file. The schema is made of modules ("core",
// then e.g. "labels"), each with its own ordered migrations 1, 2, 3, ...; the table
// rivage_schema records each module's version. A module adds its tables by handing its
// SchemaModule to Project::Migrate(); each migration runs in its own transaction.
namespace rivage::project {

struct Migration {
  int version = 0;          // 1, 2, ... in order, without gaps
  std::string description;  // for messages and docs
  std::string sql;          // statements run as one transaction
};

struct SchemaModule {
  std::string name;  // "core", "labels", ...
  std::vector<Migration> migrations;
  int latest() const { return migrations.empty() ? 0 : migrations.back().version; }
  // Throws rivage::Error when the versions are not 1, 2, ... in order.
  void Check() const;
};

// The tables of this module (surveys, alignments, view sets, comparisons, pairs).
const SchemaModule& CoreSchema();

// The project file's SQLite application_id ('RIVG').
inline constexpr int kApplicationId = 0x52495647;

}  // namespace rivage::project
