#include "planner/instruction.hpp"

#include "base/utf8.hpp"

#include <gtest/gtest.h>

namespace saycan::planner {
namespace {

using base::invalid_utf8_at;

TEST(Instruction, WhitespaceBecomesSingleSpaces) {
  EXPECT_EQ(checked_instruction("bring me a snack"), "bring me a snack");
  EXPECT_EQ(checked_instruction("  bring me\n\ta  snack \r\n"), "bring me a snack");
  EXPECT_EQ(checked_instruction("bring me a crème brûlée"), "bring me a crème brûlée");
}

TEST(Instruction, EmptyOrBlankIsRefused) {
  EXPECT_THROW(checked_instruction(""), InstructionError);
  EXPECT_THROW(checked_instruction(" \n\t "), InstructionError);
}

TEST(Instruction, AtMostAThousandBytes) {
  EXPECT_NO_THROW(checked_instruction(std::string(1000, 'a')));
  try {
    checked_instruction(std::string(1001, 'a'));
    FAIL() << "accepted 1001 bytes";
  } catch (const InstructionError& e) {
    EXPECT_NE(std::string(e.what()).find("1001"), std::string::npos) << e.what();
  }
  // Bytes, not characters: 500 two-byte characters fit, 501 do not.
  std::string wide;
  for (int i = 0; i < 500; ++i) wide += "é";
  EXPECT_NO_THROW(checked_instruction(wide));
  EXPECT_THROW(checked_instruction(wide + "é"), InstructionError);
}

TEST(Instruction, InvalidUtf8IsRefusedWithItsOffset) {
  EXPECT_EQ(invalid_utf8_at("plain"), std::string_view::npos);
  EXPECT_EQ(invalid_utf8_at("caf\xC3\xA9 \xF0\x9F\x8D\xAA"), std::string_view::npos);  // é, a cookie
  EXPECT_EQ(invalid_utf8_at("ab\xFF"), 2u);                                            // never a lead byte
  EXPECT_EQ(invalid_utf8_at("ab\x80"), 2u);                                            // a stray continuation byte
  EXPECT_EQ(invalid_utf8_at("a\xC3"), 1u);                                             // cut short
  EXPECT_EQ(invalid_utf8_at("a\xE2\x28\xA1"), 1u);                                     // a bad continuation byte
  EXPECT_EQ(invalid_utf8_at("\xC0\xAF"), 0u);                                          // overlong '/'
  EXPECT_EQ(invalid_utf8_at("\xE0\x80\xAF"), 0u);                                      // overlong, three bytes
  EXPECT_EQ(invalid_utf8_at("x\xED\xA0\x80"), 1u);                                     // a UTF-16 surrogate
  EXPECT_EQ(invalid_utf8_at("\xF4\x90\x80\x80"), 0u);                                  // past U+10FFFF
  try {
    checked_instruction("bring me \xC3 snack");
    FAIL() << "accepted invalid UTF-8";
  } catch (const InstructionError& e) {
    EXPECT_NE(std::string(e.what()).find("byte 9"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace saycan::planner
