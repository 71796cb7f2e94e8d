#include "dashboard/instruction_body.hpp"

#include <gtest/gtest.h>

namespace saycan::dashboard {
namespace {

std::string refusal(const std::string& body) {
  try {
    parse_instruction_body(body);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(InstructionBody, ReadsTextModeAndStepLimit) {
  const auto b = parse_instruction_body(R"({"text": "bring me a snack", "mode": "saycan", "step_limit": 7})");
  EXPECT_EQ(b.text, "bring me a snack");
  EXPECT_EQ(b.mode, "saycan");
  EXPECT_EQ(b.step_limit, 7);
  EXPECT_EQ(parse_instruction_body(R"({"text": "x"})").step_limit, 0);
}

TEST(InstructionBody, SaysWhatIsWrong) {
  EXPECT_EQ(refusal("{\"text\": "), "the body is not JSON");
  EXPECT_EQ(refusal(""), "the body is not JSON");
  EXPECT_EQ(refusal("[1]"), "the body must be a JSON object {\"text\": ...}");
  EXPECT_EQ(refusal("{}"), "\"text\" is missing");
  EXPECT_EQ(refusal(R"({"text": ""})"), "\"text\" is empty");
  EXPECT_EQ(refusal(R"({"text": 3})"), "\"text\" must be a string");
  EXPECT_EQ(refusal(R"({"text": "x", "robot": "a"})"), "unknown key \"robot\" (known: text, mode, step_limit)");
  EXPECT_EQ(refusal(R"({"text": "x", "step_limit": 0})"), "\"step_limit\" must be a whole number from 1 to 100");
  EXPECT_EQ(refusal(R"({"text": "x", "step_limit": 1e300})"), "\"step_limit\" must be a whole number from 1 to 100");
  EXPECT_EQ(refusal(R"({"text": "x", "mode": 1})"), "\"mode\" must be a string of at most 64 bytes");
  EXPECT_EQ(refusal("{\"text\": \"" + std::string(1001, 'a') + "\"}"),
            "\"text\" is 1001 bytes, over the 1000 a service accepts");
  EXPECT_EQ(refusal(std::string(5000, '[')), "the body is not JSON");
}

}  // namespace
}  // namespace saycan::dashboard
