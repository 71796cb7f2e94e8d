// What the output rows of plugged-in skills' words read beside the model's final hidden state
// (lm/output_rows.hpp): the request's words, as the mean of their token embeddings scaled to
// unit RMS. A model trained only on its own skills keeps little of a new verb of the request
// in its final state; the embeddings keep all of it, and words of like meaning lie close
// (the shipped model's are GloVe vectors, projected), so that a skill's words learned from
// "clean the table" also answer "wipe down the counter top".
#pragma once

#include "lm/language_model.hpp"

#include <string_view>
#include <vector>

namespace saycan::planner {

// n_embd floats; all zero for a request of no tokens.
std::vector<float> request_context(const lm::LanguageModel& model, std::string_view request);

}  // namespace saycan::planner
