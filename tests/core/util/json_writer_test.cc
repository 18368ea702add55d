#include "core/util/json_writer.h"

#include <gtest/gtest.h>

#include <cmath>

namespace rivage {
namespace {

TEST(JsonWriter, CompactNesting) {
  JsonWriter json(false);
  json.BeginObject().Field("a", 1).Key("b").BeginArray().Value(1.5).Value("x").Null().EndArray();
  json.Key("c").BeginObject().EndObject().Field("d", true).EndObject();
  EXPECT_EQ(json.str(), R"({"a":1,"b":[1.5,"x",null],"c":{},"d":true})");
}

TEST(JsonWriter, EscapesStrings) {
  EXPECT_EQ(JsonWriter::Escape("a\"b\\c\nd\x01"), "a\\\"b\\\\c\\nd\\u0001");
}

TEST(JsonWriter, NonFiniteNumbersBecomeNull) {
  JsonWriter json(false);
  json.BeginArray().Value(std::nan("")).Value(INFINITY).Value(1389015182.7).EndArray();
  EXPECT_EQ(json.str(), "[null,null,1389015182.7]");
}

TEST(JsonWriter, PrettyOutputHasOneKeyPerLine) {
  JsonWriter json(true);
  json.BeginObject().Field("line", 5).Field("file", "f.csv").EndObject();
  EXPECT_EQ(json.str(), "{\n  \"line\": 5,\n  \"file\": \"f.csv\"\n}\n");
}

}  // namespace
}  // namespace rivage
