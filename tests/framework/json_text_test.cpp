// The strict JSON reader: positions of syntax errors, out-of-range numbers and duplicate keys,
// worked out by counting characters of the texts below.

#include "columba/json_text.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "columba/error.hpp"
#include "framework_test_support.hpp"

namespace columba {
namespace {

using ::testing::HasSubstr;

JsonTextFailure failure_of(const std::string& text) {
  JsonTextFailure failure;
  EXPECT_FALSE(try_parse_json(text, failure).has_value()) << text;
  return failure;
}

TEST(JsonText, ParsesValidTextLikeThePlainParser) {
  const std::string text =
      R"({"a": [1, 2.5, "x", null, true], "b": {"c": {}}, "d": 18446744073709551615})";
  JsonTextFailure failure;
  const auto value = try_parse_json(text, failure);
  ASSERT_TRUE(value.has_value()) << failure.reason;
  EXPECT_EQ(*value, nlohmann::json::parse(text));
}

TEST(JsonText, ASyntaxErrorHasTheLineAndColumnOfTheBadCharacter) {
  const auto f = failure_of("{\"stages\": [\n  \"pso\",\n  ]\n}\n");
  EXPECT_EQ(f.line, 3u);
  EXPECT_EQ(f.column, 3u);  // the ']'
  EXPECT_THAT(f.reason, HasSubstr("JSON syntax error: "));
  EXPECT_THAT(f.reason, ::testing::Not(HasSubstr("json.exception")));
}

TEST(JsonText, ANumberBeyondADoubleIsRefusedAtItsFirstCharacter) {
  const auto f = failure_of("{\"a\": 1,\n \"bb\": -1e400}");
  EXPECT_EQ(f.line, 2u);
  EXPECT_EQ(f.column, 8u);  // ` "bb": ` is 7 characters
  EXPECT_EQ(f.reason, "number out of range: -1e400");
}

TEST(JsonText, ADuplicateKeyIsRefusedAtItsSecondOccurrence) {
  const auto f = failure_of("{\"w\": 1, \"x\": {\"w\": 2},\n  \"w\": 3}");
  EXPECT_EQ(f.line, 2u);
  EXPECT_EQ(f.column, 3u);
  EXPECT_EQ(f.reason, "duplicate key \"w\"");
}

TEST(JsonText, TheSameKeyInDifferentObjectsIsNoDuplicate) {
  JsonTextFailure failure;
  EXPECT_TRUE(try_parse_json(R"([{"w": 1}, {"w": 2, "v": {"w": 3}}])", failure).has_value())
      << failure.reason;
}

TEST(JsonText, ADuplicateKeyWithEscapedQuotesIsFoundAtItsOpeningQuote) {
  const auto f = failure_of(R"({"a\"b": 1, "a\"b": 2})");
  EXPECT_EQ(f.line, 1u);
  EXPECT_EQ(f.column, 13u);
  EXPECT_EQ(f.reason, "duplicate key \"a\"b\"");
}

TEST(JsonText, ParseJsonThrowsAUsageErrorWithSourceLineAndColumn) {
  const Error e = test::expect_error([] { parse_json("{\"a\": 1e999}", "f.json"); });
  EXPECT_TRUE(e.is_usage());
  EXPECT_STREQ(e.what(), "f.json:1:7: number out of range: 1e999");
}

TEST(JsonText, EmptyAndTrailingTextAreSyntaxErrors) {
  EXPECT_THAT(failure_of("").reason, HasSubstr("JSON syntax error"));
  const auto f = failure_of("{} x");
  EXPECT_EQ(f.column, 4u);
}

TEST(JsonText, DeepNestingDoesNotOverflowTheStack) {
  const std::string text = std::string(100000, '[') + std::string(100000, ']');
  JsonTextFailure failure;
  EXPECT_TRUE(try_parse_json(text, failure).has_value()) << failure.reason;
}

}  // namespace
}  // namespace columba
