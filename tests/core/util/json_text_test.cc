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

}  // namespace
}  // namespace gazelab
