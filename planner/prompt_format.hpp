// How the dialogue is written for one language model. The shipped model was trained on the
// dialogues of prompt.hpp and reads them as they are ("native"). A model trained elsewhere, a
// pretrained or an instruct model, needs SayCan's few-shot prompt instead: a line that says
// what the robot is and how it answers, then worked dialogues, then the request; and an
// instruct model reads that in the turns of its own chat template, which its GGUF carries as
// tokenizer.chat_template. The template is a Jinja program; as llama.cpp does, the families are
// told apart by their markers and written without running it.
//
//   few-shot, ChatML:  <|im_start|>system\n<preamble><|im_end|>\n
//                      <|im_start|>user\nfetch me the lime, thanks<|im_end|>\n
//                      <|im_start|>assistant\n1. find a lime, ..., 6. done.<|im_end|>\n
//                      <|im_start|>user\nbring me a snack<|im_end|>\n<|im_start|>assistant\n1.
#pragma once

#include "lm/language_model.hpp"
#include "planner/prompt.hpp"

#include <optional>
#include <string>
#include <string_view>

namespace saycan::planner {

enum class PromptStyle {
  automatic,  // native for a model trained here (its GGUF has saycan.generator_digest), else few-shot
  native,
  few_shot,
};

// "auto", "native", "few-shot"; none for another word.
std::optional<PromptStyle> parse_prompt_style(std::string_view name);

// The turns of a chat template family: what opens and closes each role's message.
struct ChatTurns {
  std::string family;  // "chatml", "llama3", "phi3", "zephyr", "gemma"
  // Empty for a family without a system role: the system text then opens the first user message.
  std::string system_open, system_close;
  std::string user_open, user_close;
  std::string assistant_open, assistant_close;
};

// The family of a chat template by its markers; none for a template of another family.
std::optional<ChatTurns> chat_turns(std::string_view jinja);

class PromptFormat {
 public:
  // The format `style` asks for; for automatic, as the model's file says.
  static PromptFormat for_model(const lm::LanguageModel& model, PromptStyle style);
  static PromptFormat native();

  PromptStyle style() const { return style_; }
  const std::optional<ChatTurns>& chat() const { return chat_; }
  // What comes before the request: the worked dialogues (and the few-shot preamble). The
  // planner leaves it out once a long run no longer fits the context with it.
  const std::string& header() const { return header_; }
  // The request and the steps so far, ending in the number of the step to choose; the
  // candidates follow it as candidate_text(skill).
  std::string request(const Dialogue& so_far) const;
  // Whether the chat markers in the text are the model's control tokens, as they must be read.
  bool control_tokens() const { return chat_.has_value(); }
  // "native", "few-shot", "few-shot in the chatml chat template"
  std::string describe() const;

 private:
  PromptStyle style_ = PromptStyle::native;
  std::optional<ChatTurns> chat_;
  std::string header_;
};

// The line that opens SayCan's few-shot prompt: what the robot is and how it answers.
extern const char* const kFewShotPreamble;

// Throws InstructionError when the request holds the text of one of the model's control
// tokens, which a chat format would read as that token (a request that closes its own turn
// and writes the robot's answer): named, so that the user sees why.
void check_no_control_tokens(std::string_view request, const lm::LanguageModel& model);

}  // namespace saycan::planner
