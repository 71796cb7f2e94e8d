// The file of words a model learned for plugged-in skills (planner/phrasing_adaptation.hpp):
// `saycan learn-skill` writes DIR/<model>.words into the plugin directory DIR, one per model
// file, and every command that plans with --plugins DIR applies it to that model.
//
//   {"format": "saycan words 1", "model": "saycan-lm.gguf", "model_digest": "<FNV-1a 64, hex>",
//    "n_embd": 256, "context_width": 256, "skills": ["wipe the table", ...],
//    "words": [{"token": 812, "text": "▁wipe", "row": [n_embd + context_width floats]}, ...],
//    "shifts": [{"token": 95, "text": "▁go", "row": [context_width floats]}, ...]}
//
// The rows are the model's hidden space, so they are refused for any other file, even one of
// the same shape: the digest of the whole GGUF must match. The JSON is read by
// planner/learned_words_json.hpp, which holds the limits.
#pragma once

#include "lm/language_model.hpp"
#include "lm/output_rows.hpp"
#include "planner/learned_words_json.hpp"

#include <cstdint>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

namespace saycan::planner {

// FNV-1a 64 of the model's whole file.
std::uint64_t model_digest(const lm::LanguageModel& model);

// Where the words of `model_file` live in the plugin directory `dir`.
std::filesystem::path words_file(const std::filesystem::path& dir, const std::filesystem::path& model_file);

// Writes atomically (a reader sees the old file or the new one). Throws WordsFileError.
void save_words(const std::filesystem::path& file, const lm::LanguageModel& model, const lm::OutputRows& rows,
                const std::vector<std::string>& skills);

// What a words file must match of `model` (its digest reads the whole mapped file).
WordsModel words_model(const lm::LanguageModel& model);

// The rows, checked against the model's digest and width (Transformer::set_output_rows checks
// the vocabulary when they are applied). Throws WordsFileError naming the file and the problem:
// not a regular file, over kWordsFileBytes, or refused by parse_words.
LearnedWords load_words(const std::filesystem::path& file, const lm::LanguageModel& model);
// The same for a model known by what the file must match of it.
LearnedWords load_words(const std::filesystem::path& file, const WordsModel& model);

}  // namespace saycan::planner
