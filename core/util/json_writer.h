#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace rivage {

// A small streaming JSON writer for machine-readable CLI output and reports. Keys and values
// are appended in order; commas and escaping are handled here. Non-finite numbers are written
// as null (JSON has no NaN).
class JsonWriter {
 public:
  explicit JsonWriter(bool pretty = true) : pretty_(pretty) {}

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

  const std::string& str() const { return out_; }

  static std::string Escape(std::string_view text);

 private:
  void BeforeValue();
  void NewLine();

  bool pretty_;
  std::string out_;
  // Per nesting level: whether something was already written at that level.
  std::vector<bool> has_items_;
  bool after_key_ = false;
};

}  // namespace rivage
