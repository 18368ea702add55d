#pragma once

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>

namespace rivage {

// Builds a JSON document for machine-readable CLI output and reports, key by key in order,
// on nlohmann-json (an ordered_json tree, kept out of this header: it costs every file that
// includes it ~1 s of compile time). Non-finite numbers are written as null (JSON has no NaN),
// bytes that are not UTF-8 as U+FFFD (a path or a CSV line quoted in a message may hold any).
class JsonWriter {
 public:
  explicit JsonWriter(bool pretty = true);
  ~JsonWriter();
  JsonWriter(const JsonWriter&) = delete;
  JsonWriter& operator=(const JsonWriter&) = delete;

  JsonWriter& BeginObject();
  JsonWriter& EndObject();
  JsonWriter& BeginArray();
  JsonWriter& EndArray();
  JsonWriter& Key(std::string_view key);

  JsonWriter& Value(std::string_view value);
  JsonWriter& Value(const char* value) { return Value(std::string_view(value)); }
  JsonWriter& Value(const std::string& value) { return Value(std::string_view(value)); }
  JsonWriter& Value(double value);
  JsonWriter& Value(int64_t value);
  JsonWriter& Value(int value) { return Value(static_cast<int64_t>(value)); }
  JsonWriter& Value(uint32_t value) { return Value(static_cast<int64_t>(value)); }
  JsonWriter& Value(uint64_t value) { return Value(static_cast<int64_t>(value)); }
  JsonWriter& Value(bool value);
  JsonWriter& Null();

  template <typename T>
  JsonWriter& Field(std::string_view key, const T& value) {
    Key(key);
    return Value(value);
  }

  // The document: pretty, two spaces per level and a final newline after an object; else
  // compact. Throws rivage::Error while an object or array is still open.
  const std::string& str() const;

 private:
  struct Tree;
  std::unique_ptr<Tree> tree_;
  bool pretty_;
  mutable std::string out_;
};

}  // namespace rivage
