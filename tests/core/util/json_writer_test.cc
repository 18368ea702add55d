#include "core/util/json_writer.h"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>

#include "core/util/error.h"

namespace rivage {
namespace {

TEST(JsonWriter, CompactNestingKeepsTheKeyOrder) {
  JsonWriter json(false);
  json.BeginObject().Field("b", 1).Key("a").BeginArray().Value(1.5).Value("x").Null().EndArray();
  json.Key("c").BeginObject().EndObject().Field("d", true).EndObject();
  EXPECT_EQ(json.str(), R"({"b":1,"a":[1.5,"x",null],"c":{},"d":true})");
}

TEST(JsonWriter, EscapesStringsAndReplacesBytesThatAreNotUtf8) {
  JsonWriter json(false);
  json.BeginArray().Value("a\"b\\c\nd\x01").Value("caf\xc3\xa9 \xff!").EndArray();
  EXPECT_EQ(json.str(), "[\"a\\\"b\\\\c\\nd\\u0001\",\"caf\xc3\xa9 \xef\xbf\xbd!\"]");
  const auto parsed = nlohmann::json::parse(json.str());
  EXPECT_EQ(parsed[0], "a\"b\\c\nd\x01");
}

TEST(JsonWriter, NonFiniteNumbersBecomeNullAndNumbersRoundTrip) {
  JsonWriter json(false);
  json.BeginArray().Value(std::nan("")).Value(INFINITY).Value(1389015182.7).Value(0.1 + 0.2);
  json.Value(int64_t{-9007199254740993}).EndArray();
  const auto parsed = nlohmann::json::parse(json.str());
  EXPECT_TRUE(parsed[0].is_null());
  EXPECT_TRUE(parsed[1].is_null());
  EXPECT_EQ(parsed[2].get<double>(), 1389015182.7);
  EXPECT_EQ(parsed[3].get<double>(), 0.1 + 0.2);  // every bit (the old writer kept 15 digits)
  EXPECT_EQ(parsed[4].get<int64_t>(), -9007199254740993);
}

TEST(JsonWriter, PrettyOutputHasOneKeyPerLine) {
  JsonWriter json(true);
  json.BeginObject().Field("line", 5).Field("file", "f.csv").EndObject();
  EXPECT_EQ(json.str(), "{\n  \"line\": 5,\n  \"file\": \"f.csv\"\n}\n");
}

TEST(JsonWriter, MisuseIsAnErrorNotABrokenDocument) {
  JsonWriter open;
  open.BeginObject().Field("a", 1);
  EXPECT_THROW(open.str(), Error);
  JsonWriter keyless;
  keyless.BeginObject();
  EXPECT_THROW(keyless.Value(1), Error);
  JsonWriter mismatched;
  mismatched.BeginArray();
  EXPECT_THROW(mismatched.EndObject(), Error);
}

}  // namespace
}  // namespace rivage
