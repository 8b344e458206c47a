#include "util/json_text.h"

#include <gtest/gtest.h>

namespace gazelab {
namespace {

TEST(JsonText, EscapesQuotesBackslashesAndControlCharacters) {
  EXPECT_EQ(jsonEscape("plain/path_1"), "plain/path_1");
  EXPECT_EQ(jsonEscape("a \"b\" c\\d"), "a \\\"b\\\" c\\\\d");
  EXPECT_EQ(jsonEscape("line\nnext\ttab\x01"), "line\\nnext\\u0009tab\\u0001");
  EXPECT_EQ(jsonQuoted("E1 \"greet\""), "\"E1 \\\"greet\\\"\"");
}

// evaluate wrote `nan` into its JSON, which was then not JSON.
TEST(JsonText, NonFiniteNumbersBecomeNullOutsideStrings) {
  EXPECT_EQ(jsonWithoutNonFinite("{\"a\": nan, \"b\": -nan, \"c\": [inf, -inf, 1e-5, -3.25], \"d\": \"nan inf\", \"e\": true}"),
            "{\"a\": null, \"b\": null, \"c\": [null, null, 1e-5, -3.25], \"d\": \"nan inf\", \"e\": true}");
  EXPECT_FALSE(jsonSyntaxError(jsonWithoutNonFinite("{\"x\": [nan, 2]}")).has_value());
}

TEST(JsonText, SyntaxErrorsAreFoundWithTheirLine) {
  EXPECT_FALSE(jsonSyntaxError("{\"format\": \"gazelab-session\",\n \"seed\": 7, \"n\": [1, 2.5e3, -0.1], \"ok\": true, \"x\": null}\n").has_value());
  EXPECT_EQ(jsonSyntaxError("{\"a\": 1,\n \"b\": nan}").value_or(""), "line 2: expected null");
  EXPECT_EQ(jsonSyntaxError("{\"a\": 1,\n \"b\": inf}").value_or(""), "line 2: not a JSON value");
  EXPECT_EQ(jsonSyntaxError("{\"a\": \"cut").value_or(""), "line 1: a string is not closed");
  EXPECT_EQ(jsonSyntaxError("{\"a\": 1").value_or(""), "line 1: expected ',' or '}' in an object");
  EXPECT_EQ(jsonSyntaxError("{} {}").value_or(""), "line 1: text after the JSON value");
  EXPECT_EQ(jsonSyntaxError("[0x1F]").value_or(""), "line 1: expected ',' or ']' in an array");
  EXPECT_EQ(jsonSyntaxError(std::string(100, '[')).value_or(""), "line 1: nested deeper than 64");
  EXPECT_TRUE(jsonSyntaxError("").has_value());
}

}  // namespace
}  // namespace gazelab
