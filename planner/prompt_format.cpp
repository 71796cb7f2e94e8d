#include "planner/prompt_format.hpp"

#include "planner/instruction.hpp"

namespace saycan::planner {
namespace {

// The assistant's message of a finished dialogue: "1. find a lime, ..., 6. done."
std::string answer(const Dialogue& d) {
  const std::string text = dialogue_text(d);  // "...Robot: 1. ..., 6. done.\n"
  const std::size_t robot = text.rfind("Robot: ");
  return text.substr(robot + 7, text.size() - robot - 8);
}

// The user's message: the Scene line, when there is one, then the request.
std::string asking(const Dialogue& d) { return d.scene.empty() ? d.instruction : d.scene + "\n" + d.instruction; }

// The steps so far of the open dialogue and the number of the next: "1. find a lime, 2."
std::string steps_so_far(const Dialogue& d) {
  const std::string prompt = step_prompt("", d);
  return prompt.substr(prompt.rfind("Robot: ") + 7);
}

}  // namespace

const char* const kFewShotPreamble =
    "Robot: Hi there, I'm a robot working in a kitchen. You can ask me to do various tasks and I'll tell you the "
    "sequence of skills I would carry out to accomplish your task, one at a time, ending with done.";

std::optional<PromptStyle> parse_prompt_style(std::string_view name) {
  if (name == "auto") return PromptStyle::automatic;
  if (name == "native") return PromptStyle::native;
  if (name == "few-shot") return PromptStyle::few_shot;
  return std::nullopt;
}

std::optional<ChatTurns> chat_turns(std::string_view jinja) {
  const auto has = [&](std::string_view marker) { return jinja.find(marker) != std::string_view::npos; };
  if (has("<|im_start|>")) {
    return ChatTurns{"chatml",       "<|im_start|>system\n",    "<|im_end|>\n", "<|im_start|>user\n",
                     "<|im_end|>\n", "<|im_start|>assistant\n", "<|im_end|>\n"};
  }
  if (has("<|start_header_id|>")) {
    return ChatTurns{"llama3",     "<|start_header_id|>system<|end_header_id|>\n\n",
                     "<|eot_id|>", "<|start_header_id|>user<|end_header_id|>\n\n",
                     "<|eot_id|>", "<|start_header_id|>assistant<|end_header_id|>\n\n",
                     "<|eot_id|>"};
  }
  if (has("<|assistant|>") && has("<|end|>")) {
    return ChatTurns{"phi3", "<|system|>\n", "<|end|>\n", "<|user|>\n", "<|end|>\n", "<|assistant|>\n", "<|end|>\n"};
  }
  if (has("<|assistant|>") && has("<|user|>")) {
    return ChatTurns{"zephyr", "<|system|>\n", "</s>\n", "<|user|>\n", "</s>\n", "<|assistant|>\n", "</s>\n"};
  }
  if (has("<start_of_turn>")) {
    return ChatTurns{"gemma",          "", "", "<start_of_turn>user\n", "<end_of_turn>\n", "<start_of_turn>model\n",
                     "<end_of_turn>\n"};
  }
  return std::nullopt;
}

PromptFormat PromptFormat::native() {
  PromptFormat f;
  f.header_ = few_shot_header();
  return f;
}

PromptFormat PromptFormat::for_model(const lm::LanguageModel& model, PromptStyle style) {
  const lm::GgufFile& file = model.transformer().file();
  if (style == PromptStyle::automatic)
    style = file.has("saycan.generator_digest") ? PromptStyle::native : PromptStyle::few_shot;
  if (style == PromptStyle::native) return native();
  PromptFormat f;
  f.style_ = PromptStyle::few_shot;
  if (const auto jinja = file.get_optional<std::string_view>("tokenizer.chat_template")) f.chat_ = chat_turns(*jinja);
  if (!f.chat_) {
    f.header_ = std::string(kFewShotPreamble) + "\n\n" + few_shot_header();
    return f;
  }
  const ChatTurns& c = *f.chat_;
  // A family without a system role reads the preamble at the top of the first user message.
  std::string pending = c.system_open.empty() ? std::string(kFewShotPreamble) + "\n\n" : "";
  if (!c.system_open.empty()) f.header_ = c.system_open + kFewShotPreamble + c.system_close;
  for (const Dialogue& d : few_shot_dialogues()) {
    f.header_ += c.user_open + pending + asking(d) + c.user_close + c.assistant_open + answer(d) + c.assistant_close;
    pending.clear();
  }
  return f;
}

std::string PromptFormat::request(const Dialogue& so_far) const {
  if (!chat_) return step_prompt("", so_far);
  return chat_->user_open + asking(so_far) + chat_->user_close + chat_->assistant_open + steps_so_far(so_far);
}

std::string PromptFormat::describe() const {
  if (style_ == PromptStyle::native) return "native";
  return chat_ ? "few-shot in the " + chat_->family + " chat template" : "few-shot";
}

void check_no_control_tokens(std::string_view request, const lm::LanguageModel& model) {
  const lm::Vocabulary& vocabulary = model.tokenizer().vocabulary();
  for (const lm::Token t : vocabulary.special_tokens()) {
    if ((vocabulary.attributes(t) & lm::kAttrControl) == 0) continue;
    const std::string& text = vocabulary.text(t);
    if (!text.empty() && request.find(text) != std::string_view::npos) {
      throw InstructionError("the instruction holds '" + text +
                             "', a control token of the language model's chat template");
    }
  }
}

}  // namespace saycan::planner
