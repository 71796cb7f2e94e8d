// Teaching the language model to say skills plugged in after its training, from the phrasings
// their authors give (skills/skill_phrasings.hpp). A model never trained on a skill's words
// gives them almost no probability: the output rows of tokens that never came next in training
// were only ever pushed down, so "wipe the table" scores p_LM ≈ 0 even after the request "wipe
// the table". The adaptation writes dialogues in the planner's own prompt (each request, with
// the Scene lines of a few kitchen states, answered by the oracle's plan for the skill), and
// beside them dialogues of the built-in skills, which the model already answers; it then fits
// the output rows of the plugged skills' new tokens (those no built-in skill text has) and of
// the other skills' first words (planner/output_row_fit.hpp): to predict every token of the
// plugged skills' dialogues, and to keep the model's own distribution at every position of the
// built-in ones. Nothing else of the model changes, and the fitted rows learn to stay low where
// the new words do not belong.
#pragma once

#include "lm/language_model.hpp"
#include "planner/output_row_fit.hpp"
#include "sim/scene.hpp"
#include "sim/symbolic_state.hpp"
#include "skills/skill_phrasings.hpp"
#include "skills/skill_registry.hpp"

#include <cstddef>
#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace saycan::planner {

struct PhrasingAdaptation {
  lm::OutputRows rows;
  std::vector<std::string> words;  // the fitted tokens, as the tokenizer writes them
  std::size_t dialogues = 0;       // written with the phrasings, and with the built-in skills
  std::size_t positions = 0;       // tokens predicted in them
  double loss_before = 0.0;        // mean cross-entropy per position, nats
  double loss_after = 0.0;
};

// How far an adaptation has come: `done` of `total` dialogues read through the model, then,
// `fitting`, of the fit's iterations.
struct AdaptationProgress {
  bool fitting = false;
  std::size_t done = 0;
  std::size_t total = 0;
};

// Fits the rows for the skills of `phrasings` (each a registered skill), the model's own rows
// as the start. `states` are the kitchen states to write the dialogues from (at least one), to
// be varied: where the robot stands, what it holds, where things lie; those from which the
// skill takes no short plan are passed over. Throws std::invalid_argument
// when the phrased skills have no token that the built-in skills lack: then there is nothing
// the rows could teach. `progress`, when given, is called after each dialogue and iteration.
PhrasingAdaptation adapt_to_phrasings(const lm::LanguageModel& model, const skills::SkillRegistry& registry,
                                      const sim::Scene& scene, std::span<const skills::SkillPhrasings> phrasings,
                                      std::span<const sim::SymbolicState> states, RowFitOptions options = {},
                                      const std::function<void(const AdaptationProgress&)>& progress = {});

// `count` kitchen states to learn from, drawn from `start` with `seed`: the robot at any
// location, holding nothing half of the time and any one object otherwise, and half of the
// time one other object moved to any location.
std::vector<sim::SymbolicState> varied_states(const sim::SymbolicState& start, const sim::Scene& scene,
                                              std::size_t count, std::uint64_t seed);

}  // namespace saycan::planner
