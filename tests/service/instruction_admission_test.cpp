// What an instruction from the wire must be to be queued, without a participant.
#include "service/instruction_admission.hpp"

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace saycan::service {
namespace {

Instruction instruction(std::string text, std::string mode = "", int step_limit = 0) {
  return {"req-1", "robot-1", std::move(text), std::move(mode), step_limit};
}

TEST(InstructionAdmission, DefaultsFillWhatTheInstructionLeavesOut) {
  const auto r = admitted_request(instruction("bring me a snack"), planner::Mode::no_affordance, 16);
  EXPECT_EQ(r.id, "req-1");
  EXPECT_EQ(r.text, "bring me a snack");
  EXPECT_EQ(r.mode, planner::Mode::no_affordance);
  EXPECT_EQ(r.step_limit, 16);
  const auto s = admitted_request(instruction("bring me a snack", "affordance-only", 5), planner::Mode::saycan, 16);
  EXPECT_EQ(s.mode, planner::Mode::affordance_only);
  EXPECT_EQ(s.step_limit, 5);
}

TEST(InstructionAdmission, EachBadFieldIsRefusedByName) {
  const auto refusal = [](const Instruction& in) {
    try {
      admitted_request(in, planner::Mode::saycan, 16);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string("admitted");
  };
  EXPECT_NE(refusal(instruction("")).find("empty"), std::string::npos) << refusal(instruction(""));
  EXPECT_NE(refusal(instruction(std::string(5000, 'a'))).find("long"), std::string::npos);
  EXPECT_NE(refusal(instruction("wipe \xff the table")).find("UTF-8"), std::string::npos);
  EXPECT_NE(refusal(instruction("bring me a snack", "fastest")).find("fastest"), std::string::npos);
  EXPECT_NE(refusal(instruction("bring me a snack", "", 101)).find("step limit 101"), std::string::npos);
  EXPECT_NE(refusal(instruction("bring me a snack", "", -1)).find("step limit -1"), std::string::npos);
}

TEST(InstructionAdmission, RequestIdsArePrintableAsciiOfBoundedLength) {
  EXPECT_EQ(request_id_problem("host-12-7"), "");
  EXPECT_NE(request_id_problem(std::string(kMaxRequestIdBytes + 1, 'x')).find("bytes long"), std::string::npos);
  const auto escaped = request_id_problem("a\x1b[2Jb");
  EXPECT_NE(escaped.find("printable ASCII"), std::string::npos);
  EXPECT_EQ(escaped.find('\x1b'), std::string::npos) << "the id is escaped in the message";
  EXPECT_NE(request_id_problem("two words").find("printable ASCII"), std::string::npos);
}

TEST(InstructionAdmission, OnlyPrintableTextIsEchoed) {
  EXPECT_EQ(echoed_text("bring me a snack"), "bring me a snack");
  EXPECT_EQ(echoed_text("wipe \xff the table"), "");
  EXPECT_EQ(echoed_text(std::string(5000, 'a')), "");
}

}  // namespace
}  // namespace saycan::service
