// Text from the wire, escaped before any client prints it.
#include "service/terminal_text.hpp"

#include <gtest/gtest.h>

namespace saycan::service {
namespace {

TEST(TerminalText, PrintableTextStaysAsItIs) {
  EXPECT_EQ(terminal_text("bring me a snack"), "bring me a snack");
  EXPECT_EQ(terminal_text("crème brûlée, 寿司, 🍎"), "crème brûlée, 寿司, 🍎");
  EXPECT_EQ(terminal_text(""), "");
}

TEST(TerminalText, ControlCharactersAreEscaped) {
  EXPECT_EQ(terminal_text("\x1b[2Jhi"), "\\x1b[2Jhi");
  EXPECT_EQ(terminal_text("a\nb\tc\rd\x7f"), "a\\x0ab\\x09c\\x0dd\\x7f");
  EXPECT_EQ(terminal_text(std::string("nul\0end", 7)), "nul\\x00end");
  EXPECT_EQ(terminal_text("\x1b]0;owned\x07"), "\\x1b]0;owned\\x07");
  // C1 as UTF-8 (U+009B, the one-byte CSI) and a right-to-left override.
  EXPECT_EQ(terminal_text("\xc2\x9b"
                          "31m"),
            "\\u009b31m");
  EXPECT_EQ(terminal_text("abc\xe2\x80\xae"
                          "fed"),
            "abc\\u202efed");
}

TEST(TerminalText, InvalidUtf8IsEscapedByteByByte) {
  EXPECT_EQ(terminal_text("\xff\xfe"), "\\xff\\xfe");
  EXPECT_EQ(terminal_text("cut \xe2\x80"), "cut \\xe2\\x80");
  EXPECT_EQ(terminal_text("\xc0\xaf"), "\\xc0\\xaf");  // overlong '/'
  EXPECT_EQ(terminal_text("\x9b"
                          "2J"),
            "\\x9b2J");  // a bare C1 byte
}

TEST(TerminalText, EveryTextOfAMessageIsEscaped) {
  Status s{"id\x1b", "robot\x1b", RequestState::failed, 1, "why\x1b", "what\x1b"};
  escape_for_terminal(s);
  EXPECT_EQ(s.request_id, "id\\x1b");
  EXPECT_EQ(s.robot_id, "robot\\x1b");
  EXPECT_EQ(s.message, "why\\x1b");
  EXPECT_EQ(s.instruction, "what\\x1b");

  World w;
  w.robot_id = "r";
  w.state.robot_at = "table\x1b";
  w.state.holding = "apple\x07";
  w.state.objects = {{"coke\x1b", "table\x1b"}};
  w.state.drawers_open = {{"drawer\x1b", true}};
  escape_for_terminal(w);
  EXPECT_EQ(*w.state.robot_at, "table\\x1b");
  EXPECT_EQ(*w.state.holding, "apple\\x07");
  EXPECT_EQ(w.state.objects.at("coke\\x1b"), "table\\x1b");
  EXPECT_TRUE(w.state.drawers_open.at("drawer\\x1b"));

  ScoreTable t;
  t.step.chosen = "pick\x1b";
  t.step.reason = "slipped\x1b";
  t.step.rows.push_back({});
  t.step.rows[0].skill = "find\x1b";
  escape_for_terminal(t);
  EXPECT_EQ(t.step.chosen, "pick\\x1b");
  EXPECT_EQ(t.step.reason, "slipped\\x1b");
  EXPECT_EQ(t.step.rows[0].skill, "find\\x1b");

  SkillList l{"r", {{"wipe\x1b", "composite\x1b", "/x\x1b.so"}}};
  escape_for_terminal(l);
  EXPECT_EQ(l.skills[0].text, "wipe\\x1b");
  EXPECT_EQ(l.skills[0].family, "composite\\x1b");
  EXPECT_EQ(l.skills[0].origin, "/x\\x1b.so");
}

}  // namespace
}  // namespace saycan::service
