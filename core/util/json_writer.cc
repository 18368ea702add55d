#include "core/util/json_writer.h"

#include <cmath>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/util/error.h"

namespace rivage {

using Json = nlohmann::ordered_json;

struct JsonWriter::Tree {
  Json root;
  bool has_root = false;
  std::vector<Json*> open;  // the objects and arrays being filled, innermost last
  std::string key;          // the key of the next value in an object
  bool has_key = false;

  // Where the next value goes: the root, after a key in an object, or the end of an array.
  Json* Add(Json value) {
    if (open.empty()) {
      RIVAGE_CHECK(!has_root, "JsonWriter: a second value at the top level");
      root = std::move(value);
      has_root = true;
      return &root;
    }
    Json& parent = *open.back();
    if (parent.is_object()) {
      RIVAGE_CHECK(has_key, "JsonWriter: a value in an object needs a Key() first");
      has_key = false;
      Json& slot = parent[key];
      slot = std::move(value);
      return &slot;
    }
    parent.push_back(std::move(value));
    return &parent.back();
  }
  void Close(bool object) {
    RIVAGE_CHECK(!open.empty() && open.back()->is_object() == object && !has_key,
                 "JsonWriter: End does not match Begin");
    open.pop_back();
  }
};

JsonWriter::JsonWriter(bool pretty) : tree_(std::make_unique<Tree>()), pretty_(pretty) {}

JsonWriter::~JsonWriter() = default;

JsonWriter& JsonWriter::BeginObject() {
  tree_->open.push_back(tree_->Add(Json::object()));
  return *this;
}

JsonWriter& JsonWriter::EndObject() {
  tree_->Close(true);
  return *this;
}

JsonWriter& JsonWriter::BeginArray() {
  tree_->open.push_back(tree_->Add(Json::array()));
  return *this;
}

JsonWriter& JsonWriter::EndArray() {
  tree_->Close(false);
  return *this;
}

JsonWriter& JsonWriter::Key(std::string_view key) {
  RIVAGE_CHECK(!tree_->open.empty() && tree_->open.back()->is_object() && !tree_->has_key,
               "JsonWriter: Key() outside an object");
  tree_->key = std::string(key);
  tree_->has_key = true;
  return *this;
}

JsonWriter& JsonWriter::Value(std::string_view value) {
  tree_->Add(Json(std::string(value)));
  return *this;
}

JsonWriter& JsonWriter::Value(double value) {
  tree_->Add(std::isfinite(value) ? Json(value) : Json(nullptr));
  return *this;
}

JsonWriter& JsonWriter::Value(int64_t value) {
  tree_->Add(Json(value));
  return *this;
}

JsonWriter& JsonWriter::Value(bool value) {
  tree_->Add(Json(value));
  return *this;
}

JsonWriter& JsonWriter::Null() {
  tree_->Add(Json(nullptr));
  return *this;
}

const std::string& JsonWriter::str() const {
  RIVAGE_CHECK(tree_->open.empty(), "JsonWriter: an object or array is still open");
  out_ = tree_->root.dump(pretty_ ? 2 : -1, ' ', false, Json::error_handler_t::replace);
  if (pretty_ && tree_->root.is_object()) out_ += '\n';
  return out_;
}

}  // namespace rivage
