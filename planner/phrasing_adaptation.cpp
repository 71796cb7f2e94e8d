#include "planner/phrasing_adaptation.hpp"

#include "lm/session.hpp"
#include "planner/oracle.hpp"
#include "planner/prompt.hpp"
#include "planner/request_context.hpp"
#include "planner/success_predicate.hpp"
#include "sim/json_reader.hpp"

#include <algorithm>
#include <random>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

namespace saycan::planner {
namespace {

// States each request is written from (each gives the whole plan from there, and the skill
// alone from where the plan's preparation leaves the kitchen); the states tried for them; and
// the longest plan taken (the steps before the skill's own, a few, so that a request stays
// about its skill rather than about what has to be moved first).
constexpr std::size_t kStatesPerRequest = 8;
constexpr std::size_t kStatesTried = 40;
constexpr std::size_t kLongestPlan = 4;
// States each built-in request is written from, and each author's phrasing in a setting.
constexpr std::size_t kStatesPerBuiltIn = 3;
constexpr std::size_t kStatesPerSetting = 4;

// How people put a request that is a skill's own text: plugged-in skills' texts are
// imperatives, as the built-in ones are, and a request is seldom said bare. `%` is the text.
constexpr const char* kFrames[] = {"could you %", "please %", "% please",         "can you %",
                                   "% for me",    "go %",     "i'd like you to %"};

// What people say around a request: a word before it, thanks after it, a reason first. Each
// author's phrasing is also said in these, so that the request's words weigh as much in a
// longer sentence ("my kid wants to see you wave").
constexpr const char* kSettings[] = {"hey, %", "% thanks", "when you get a chance, %", "my friend is coming over, %",
                                     "ok so % alright"};

// A dialogue to predict, how much its positions weigh, and whether its target is the model's
// own distribution (a built-in dialogue, which the model answers already) or its text.
struct Example {
  Dialogue dialogue;
  float weight = 1.0f;
  bool kept = false;
};

// Requests of the built-in skills' kinds for every object and place of the scene, each with
// what it asks: taking a thing to a person, into a bin, onto a counter or a table, into a
// drawer. Positions where the plugged skills' rows must stay out of the way, in the kinds of
// requests they could take over (with the water bottle in hand, "bring me the water bottle"
// is not a shake).
std::vector<std::pair<std::string, nlohmann::json>> built_in_requests(const sim::Scene& scene) {
  std::vector<std::pair<std::string, nlohmann::json>> out;
  for (const auto& object : scene.objects()) {
    for (const auto& place : scene.locations()) {
      if (object.place == place.name) continue;
      const std::string request = place.kind == "person" ? "bring me the " + object.name
                                  : place.kind == "bin"  ? "throw away the " + object.name
                                                         : "put the " + object.name + " on the " + place.name;
      out.emplace_back(request, nlohmann::json{{"at", {object.name, place.name}}});
    }
    for (const auto& drawer : scene.drawers()) {
      out.emplace_back("put the " + object.name + " in the " + drawer.name,
                       nlohmann::json{{"at", {object.name, drawer.name}}});
    }
  }
  return out;
}

}  // namespace

PhrasingAdaptation adapt_to_phrasings(const lm::LanguageModel& model, const skills::SkillRegistry& registry,
                                      const sim::Scene& scene, std::span<const skills::SkillPhrasings> phrasings,
                                      std::span<const sim::SymbolicState> states, RowFitOptions options,
                                      const std::function<void(const AdaptationProgress&)>& progress) {
  if (states.empty()) throw std::invalid_argument("adapt_to_phrasings: no kitchen state to write Scene lines with");
  const lm::Tokenizer& tokenizer = model.tokenizer();
  std::set<std::string> phrased;
  for (const auto& p : phrasings) phrased.insert(p.skill);

  // Tokens the model already says: those of the built-in skills and of the dialogue's frame.
  std::set<lm::Token> known;
  for (const auto& entry : registry.entries()) {
    const std::string& text = entry.skill->text();
    if (entry.origin != "built-in" || phrased.count(text)) continue;
    for (lm::Token t : tokenizer.encode_continuation(candidate_text(text))) known.insert(t);
  }
  for (lm::Token t : tokenizer.encode_continuation(", 2. done.\n")) known.insert(t);

  std::vector<lm::Token> fitted;
  for (const auto& p : phrasings) {
    for (lm::Token t : tokenizer.encode_continuation(candidate_text(p.skill))) {
      if (!known.count(t) && std::find(fitted.begin(), fitted.end(), t) == fitted.end()) fitted.push_back(t);
    }
  }
  if (fitted.empty()) {
    throw std::invalid_argument(
        "the phrased skills' texts have no word the built-in skills lack: the model already says them");
  }

  // Each request after the Scene lines of a few states, taken in turn from `states`, each
  // answered by the oracle's plan for meeting it from there; the built-in skills, requests of
  // their kinds and the worked dialogues after fewer, weighted to balance the two.
  const Oracle oracle(registry);
  std::vector<Example> examples;
  std::size_t next_state = 0;
  const auto planned = [&](const std::string& request, const nlohmann::json& asked, std::size_t wanted,
                           std::vector<Example>& out) {
    const std::size_t before = out.size();
    const SuccessPredicate goal = SuccessPredicate::parse(sim::JsonReader(asked, "phrasings"), scene);
    std::size_t found = 0;
    for (std::size_t tried = 0; tried < kStatesTried && found < wanted; ++tried) {
      const sim::SymbolicState& state = states[next_state++ % states.size()];
      const auto answer = oracle.solve(state, goal);
      if (!answer || answer->plan.size() < 2 || answer->plan.size() > kLongestPlan + 1) continue;
      Dialogue d{scene_line(state), request, {}};
      for (std::size_t i = 0; i + 1 < answer->plan.size(); ++i) d.steps.push_back({answer->plan[i]});
      out.push_back({std::move(d)});
      // And from where the plan's preparation leaves the kitchen: its last skill at once.
      if (answer->plan.size() > 2) {
        sim::SymbolicState ready = state;
        for (std::size_t i = 0; i + 2 < answer->plan.size(); ++i) registry.at(answer->plan[i]).apply_ideal(ready);
        out.push_back({{scene_line(ready), request, {{answer->plan[answer->plan.size() - 2]}}}});
      }
      ++found;
    }
    return out.size() - before;
  };
  std::size_t phrased_dialogues = 0;
  for (const auto& p : phrasings) {
    std::vector<std::string> requests = {p.skill};
    requests.insert(requests.end(), p.requests.begin(), p.requests.end());
    for (std::string frame : kFrames) requests.push_back(frame.replace(frame.find('%'), 1, p.skill));
    for (const auto& request : requests)
      phrased_dialogues += planned(request, nlohmann::json{{"did", p.skill}}, kStatesPerRequest, examples);
    for (const auto& request : p.requests) {
      for (std::string setting : kSettings) {
        phrased_dialogues += planned(setting.replace(setting.find('%'), 1, request), nlohmann::json{{"did", p.skill}},
                                     kStatesPerSetting, examples);
      }
    }
  }
  if (phrased_dialogues == 0)
    throw std::invalid_argument("no kitchen state given has a short plan for the phrased skills");
  std::vector<Example> builtin;
  for (const auto& entry : registry.entries()) {
    const std::string& text = entry.skill->text();
    if (entry.origin == "built-in" && !phrased.count(text) && text != "done")
      planned(text, nlohmann::json{{"did", text}}, kStatesPerBuiltIn, builtin);
  }
  for (const auto& [request, asked] : built_in_requests(scene)) planned(request, asked, 1, builtin);
  for (const auto& d : few_shot_dialogues()) builtin.push_back({d});
  const float builtin_weight =
      static_cast<float>(phrased_dialogues) / static_cast<float>(std::max<std::size_t>(1, builtin.size()));
  for (auto& e : builtin) {
    e.weight = builtin_weight;
    e.kept = true;
    examples.push_back(std::move(e));
  }

  const std::size_t n_vocab = model.config().n_vocab, n_embd = model.config().n_embd;
  lm::Session session(model);
  session.set_context(request_context(model, ""));
  const std::size_t width = session.feature_width();
  // The first word of every other skill's text is fitted too, over the final state and the
  // request: the skills the model knows are how a new one is prepared for ("go to the user"
  // before "wave to the user"), and where it comes ("pick up the water bottle" after "find a
  // water bottle", then "shake"). So are the places the robot goes to: "wipe the table" is
  // done at the table, where a built-in request would take the sponge to the user. "done"
  // keeps its row, shifted by the request alone: every dialogue ends with it, and a row of its
  // own moved where built-in requests end ("come over to me" ended at once).
  const lm::Token done = tokenizer.encode_continuation(candidate_text("done")).front();
  std::vector<lm::Token> shifted;
  const auto fit_also = [&](lm::Token t) {
    if (std::find(fitted.begin(), fitted.end(), t) != fitted.end() ||
        std::find(shifted.begin(), shifted.end(), t) != shifted.end())
      return;
    (t == done ? shifted : fitted).push_back(t);
  };
  for (const auto& entry : registry.entries())
    fit_also(tokenizer.encode_continuation(candidate_text(entry.skill->text())).front());
  for (const auto& place : scene.locations()) {
    for (lm::Token t : tokenizer.encode_continuation(candidate_text(place.name))) fit_also(t);
  }
  RowFitPositions positions(fitted, width, shifted, width - n_embd);
  const std::string& header = few_shot_header();
  std::size_t read = 0;
  for (const auto& e : examples) {
    Dialogue opening = e.dialogue;
    opening.steps.clear();
    const std::string prompt = step_prompt(header, opening);
    const std::string whole = header + dialogue_text(e.dialogue);
    const std::vector<lm::Token> continuation =
        tokenizer.encode_continuation(std::string_view(whole).substr(prompt.size()));
    session.set_context(request_context(model, e.dialogue.instruction));
    session.set_prompt(tokenizer.encode(prompt, /*add_bos=*/true));
    const auto predicted = session.predict(continuation);
    for (std::size_t i = 0; i < continuation.size(); ++i) {
      const float* features = &predicted.features[i * width];
      const float* logits = &predicted.logits[i * n_vocab];
      if (e.kept) {
        positions.add_kept(features, logits, n_vocab, e.weight);
      } else {
        positions.add(features, logits, n_vocab, continuation[i], e.weight);
      }
    }
    if (progress) progress({false, ++read, examples.size()});
  }

  // The model's own rows over the final state, nothing yet over the request's words.
  std::vector<float> initial(fitted.size() * width, 0.0f);
  const lm::WeightMatrix& output = model.transformer().weights().output.weight;  // token_embd when tied
  for (std::size_t j = 0; j < fitted.size(); ++j) output.row(static_cast<std::size_t>(fitted[j]), &initial[j * width]);
  if (progress && !options.on_iteration) {
    options.on_iteration = [&](int done) {
      progress({true, static_cast<std::size_t>(done), static_cast<std::size_t>(options.iterations)});
    };
  }
  RowFitResult fit = fit_output_rows(positions, initial, options);

  PhrasingAdaptation out;
  out.rows = lm::OutputRows(fitted, std::move(fit.rows), n_embd, width - n_embd, shifted, std::move(fit.shifts));
  for (lm::Token t : fitted) out.words.push_back(tokenizer.vocabulary().text(t));
  out.dialogues = examples.size();
  out.positions = positions.size();
  out.loss_before = fit.loss_before;
  out.loss_after = fit.loss_after;
  return out;
}

std::vector<sim::SymbolicState> varied_states(const sim::SymbolicState& start, const sim::Scene& scene,
                                              std::size_t count, std::uint64_t seed) {
  sim::SymbolicState empty_handed = start;
  if (empty_handed.holding) empty_handed.objects.erase(*empty_handed.holding);
  empty_handed.holding.reset();
  std::mt19937_64 rng(seed);
  const auto pick = [&](std::size_t n) { return static_cast<std::size_t>(rng() % n); };
  const auto& locations = scene.locations();
  const auto& objects = scene.objects();
  std::vector<sim::SymbolicState> states;
  for (std::size_t i = 0; i < count && !locations.empty(); ++i) {
    sim::SymbolicState s = empty_handed;
    s.robot_at = locations[pick(locations.size())].name;
    if (!objects.empty() && rng() % 2 == 0) {
      s.holding = objects[pick(objects.size())].name;
      s.objects[*s.holding] = "gripper";
    }
    if (!objects.empty() && rng() % 2 == 0) {
      const std::string& moved = objects[pick(objects.size())].name;
      if (moved != s.holding) s.objects[moved] = locations[pick(locations.size())].name;
    }
    states.push_back(std::move(s));
  }
  return states;
}

}  // namespace saycan::planner
