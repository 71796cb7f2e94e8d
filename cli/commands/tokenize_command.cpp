// saycan tokenize: a GGUF file's tokenizer on one text, for checking it by hand; the ids are
// printed as llama.cpp's tokenizer test vectors write them.
#include "cli/cli.hpp"
#include "lm/gguf_file.hpp"
#include "lm/tokenizer.hpp"

#include <nlohmann/json.hpp>

#include <iostream>

namespace saycan::cli {
namespace {

int run(const Args& args) {
  const auto model = args.value("model");
  if (!model) throw UsageError("needs --model GGUF");
  if (args.positional().size() != 1) {
    throw UsageError("expects one TEXT, got " + std::to_string(args.positional().size()) + " (quote it)");
  }
  const lm::GgufFile file = lm::GgufFile::open(*model);
  const lm::Tokenizer tokenizer = lm::Tokenizer::from_gguf(file);
  const std::vector<lm::Token> tokens = tokenizer.encode(args.positional().front());
  if (args.flag("json")) {
    std::cout << nlohmann::json{{"tokens", tokens}}.dump(2) << "\n";
    return 0;
  }
  for (std::size_t i = 0; i < tokens.size(); ++i) std::cout << (i == 0 ? "" : " ") << tokens[i];
  std::cout << "\n";
  return 0;
}

}  // namespace

Command tokenize_command() {
  return {"tokenize",
          "print the token ids a GGUF model's tokenizer gives a text",
          "usage: saycan tokenize --model GGUF [--json] [--] TEXT\n"
          "\n"
          "Tokenizes TEXT with the tokenizer in the GGUF file's metadata (SentencePiece or byte-level\n"
          "BPE), exactly as llama.cpp does, and prints the ids separated by spaces, as llama.cpp's\n"
          "tokenizer tests do: no BOS, and control tokens such as <|im_start|> written in TEXT are\n"
          "plain text. Put TEXT after -- when it starts with a dash.\n",
          {{"model", "GGUF", "a model or vocabulary-only GGUF file"}, {"json", "", "{\"tokens\": [ID, ...]}"}},
          run};
}

}  // namespace saycan::cli
