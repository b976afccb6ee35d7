#include "scenarios/jsonc.h"

#include <gtest/gtest.h>

namespace rigidcal::scenarios::jsonc {
namespace {

TEST(JsoncTest, ParsesCommentsAndKeepsEverySpan) {
  const std::string text =
      "/* header */\n{\n  // a line comment\n  \"name\": \"PSM1\", /* inline */ \"n\": -1.5e-3,\n"
      "  \"list\": [1, 2, /* c */ 3,],\n  \"flag\": true, \"none\": null,\n}\n";
  const Value root = Parse(text, "t.json");
  ASSERT_EQ(root.kind, Kind::kObject);
  EXPECT_EQ(root.line, 2);
  ASSERT_EQ(root.members.size(), 5u);
  const Value* name = root.Find("name");
  ASSERT_NE(name, nullptr);
  EXPECT_EQ(name->text, "PSM1");
  EXPECT_EQ(text.substr(name->begin, name->end - name->begin), "\"PSM1\"");
  EXPECT_EQ(name->line, 4);
  EXPECT_EQ(root.Find("n")->text, "-1.5e-3");
  const Value* list = root.Find("list");
  ASSERT_EQ(list->items.size(), 3u) << "a trailing comma is accepted, as jsoncpp does";
  EXPECT_EQ(text.substr(list->begin, list->end - list->begin), "[1, 2, /* c */ 3,]");
  EXPECT_TRUE(root.Find("flag")->boolean);
  EXPECT_EQ(root.Find("none")->kind, Kind::kNull);
  EXPECT_EQ(root.Find("absent"), nullptr);
  EXPECT_EQ(IndentOf(text, name->begin), "  ");
}

TEST(JsoncTest, DecodesEscapesAndKeepsDuplicateKeys) {
  const Value root = Parse(R"({"a": "x\"y\\z\u0041", "a": 2})", "t.json");
  EXPECT_EQ(root.Find("a")->text, "x\"y\\zA");
  EXPECT_EQ(root.FindAll("a").size(), 2u);
  EXPECT_EQ(Quote("x\"y\\z\n"), R"("x\"y\\z\n")");
}

TEST(JsoncTest, RefusesWhatJsoncppRefusesWithTheLine) {
  struct Case {
    std::string text;
    int line;
    std::string message;
  };
  for (const Case& c :
       std::vector<Case>{{"{\n  name: 1\n}", 2, "expected a quoted key"},
                         {"{\n  \"a\": 'x'\n}", 2, "unexpected character"},
                         {"{\n  \"a\": \"x\n}", 2, "unterminated string"},
                         {"{\n  /* open\n}", 2, "unterminated /* comment"},
                         {"{\"a\": 1 \"b\": 2}", 1, "expected ',' or '}'"},
                         {"{\"a\": [1 2]}", 1, "expected ',' or ']'"},
                         {"{} {}", 1, "after the top-level value"},
                         {"{\"a\": 01.}", 1, "digits after '.'"},
                         // 10,000 levels overflowed the stack (fuzz_dvrk_json)
                         {"{\"a\":\n" + std::string(10000, '['), 2, "nested more than 100 deep"}}) {
    try {
      Parse(c.text, "lab.json");
      ADD_FAILURE() << "accepted: " << c.text;
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line(), c.line) << c.text;
      EXPECT_NE(std::string(e.what()).find("lab.json:" + std::to_string(c.line) + ": "),
                std::string::npos)
          << e.what();
      EXPECT_NE(std::string(e.what()).find(c.message), std::string::npos) << e.what();
    }
  }
}

TEST(JsoncTest, AppliesEditsInAnyOrderAndRefusesOverlaps) {
  const std::string text = "0123456789";
  EXPECT_EQ(ApplyEdits(text, {{7, 9, "x"}, {0, 0, "<"}, {2, 4, ""}}), "<01456x9");
  EXPECT_THROW(ApplyEdits(text, {{2, 5, "a"}, {4, 6, "b"}}), std::invalid_argument);
  EXPECT_THROW(ApplyEdits(text, {{8, 12, "a"}}), std::invalid_argument);
}

}  // namespace
}  // namespace rigidcal::scenarios::jsonc
