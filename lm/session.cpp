#include "lm/session.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "lm/eigen.hpp"
#include "lm/language_model.hpp"
#include "lm/lm_error.hpp"

namespace saycan::lm {

namespace {

// log Σ exp(logits), shifted by the maximum (Eigen's vectorised exp).
double log_sum_exp(const float* logits, std::size_t n) {
  const Eigen::Map<const Eigen::ArrayXf> l(logits, static_cast<Eigen::Index>(n));
  const float max = l.maxCoeff();
  return static_cast<double>(max) + std::log(static_cast<double>((l - max).exp().sum()));
}

}  // namespace

Session::Session(const Transformer& model, SessionOptions options)
    : model_(&model),
      n_ctx_(options.n_ctx == 0 ? model.config().n_ctx : options.n_ctx),
      pool_(std::make_unique<ThreadPool>(options.threads)),
      pass_(std::make_unique<ForwardPass>(model, *pool_, n_ctx_)),
      cache_(model.config().n_layer, model.config().n_embd_kv()) {}

Session::Session(const LanguageModel& model, SessionOptions options) : Session(model.transformer(), options) {}

void Session::check_tokens(std::span<const Token> tokens, const char* what) const {
  const std::size_t n_vocab = model_->config().n_vocab;
  for (std::size_t i = 0; i < tokens.size(); ++i) {
    if (tokens[i] < 0 || static_cast<std::size_t>(tokens[i]) >= n_vocab) {
      throw LmError(std::string(what) + ": token " + std::to_string(i) + " is id " + std::to_string(tokens[i]) +
                    ", outside the vocabulary of " + std::to_string(n_vocab));
    }
  }
}

void Session::clear() {
  cache_.resize(0);
  tokens_.clear();
  last_logits_.clear();
  last_features_.clear();
}

void Session::set_prompt(std::span<const Token> tokens) {
  check_tokens(tokens, "prompt");
  if (tokens.size() > n_ctx_) {
    throw LmError("prompt of " + std::to_string(tokens.size()) + " tokens does not fit the context of " +
                  std::to_string(n_ctx_));
  }
  const std::size_t common = static_cast<std::size_t>(
      std::mismatch(tokens_.begin(), tokens_.end(), tokens.begin(), tokens.end()).first - tokens_.begin());
  if (common == tokens.size() && common == tokens_.size()) return;
  if (tokens.empty()) {
    clear();
    return;
  }
  // The last token is evaluated again when the new prompt is a prefix of the cached one:
  // its logits are needed and only the last position's are kept.
  const std::size_t keep = std::min(common, tokens.size() - 1);
  cache_.resize(keep);
  tokens_.resize(keep);
  try {
    const std::span<const float> logits = pass_->run(Batch::sequence(tokens.subspan(keep), keep, false), cache_);
    last_logits_.assign(logits.begin(), logits.end());
    last_features_.assign(pass_->features().begin(), pass_->features().end());
  } catch (...) {
    clear();
    throw;
  }
  tokens_.assign(tokens.begin(), tokens.end());
  tokens_evaluated_ += tokens.size() - keep;
}

std::vector<float> Session::logits_all(std::span<const Token> tokens) {
  check_tokens(tokens, "logits_all");
  if (tokens.size() > n_ctx_) {
    throw LmError(std::to_string(tokens.size()) + " tokens do not fit the context of " + std::to_string(n_ctx_));
  }
  clear();
  if (tokens.empty()) return {};
  std::span<const float> logits;
  try {
    logits = pass_->run(Batch::sequence(tokens, 0, true), cache_);
  } catch (...) {
    clear();
    throw;
  }
  const std::size_t n_vocab = model_->config().n_vocab;
  tokens_.assign(tokens.begin(), tokens.end());
  last_logits_.assign(logits.end() - static_cast<std::ptrdiff_t>(n_vocab), logits.end());
  last_features_.assign(pass_->features().end() - static_cast<std::ptrdiff_t>(pass_->feature_width()),
                        pass_->features().end());
  tokens_evaluated_ += tokens.size();
  return {logits.begin(), logits.end()};
}

TokenTrie Session::checked_trie(std::span<const std::vector<Token>> candidates) const {
  if (tokens_.empty()) throw LmError("score: no prompt to score candidates after (set_prompt first)");
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    const std::string what = "candidate " + std::to_string(c);
    if (candidates[c].empty()) throw LmError(what + " has no tokens");
    check_tokens(candidates[c], what.c_str());
  }
  TokenTrie trie(candidates);
  if (tokens_.size() + trie.depth() > n_ctx_) {
    throw LmError("score: a candidate of " + std::to_string(trie.depth()) + " tokens after the prompt of " +
                  std::to_string(tokens_.size()) + " does not fit the context of " + std::to_string(n_ctx_));
  }
  return trie;
}

std::span<const float> Session::run_after_prompt(const Batch& batch) {
  const std::size_t n_prompt = tokens_.size();
  std::span<const float> logits;
  try {
    logits = pass_->run(batch, cache_);
  } catch (...) {
    cache_.resize(n_prompt);
    throw;
  }
  cache_.resize(n_prompt);  // what follows the prompt is not part of it
  tokens_evaluated_ += batch.tokens.size();
  return logits;
}

std::vector<CandidateScore> Session::score(std::span<const std::vector<Token>> candidates) {
  const TokenTrie trie = checked_trie(candidates);
  const std::size_t n_prompt = tokens_.size();

  // The trie as one batch after the prompt; logits are needed where a node has children.
  Batch batch;
  std::vector<std::int32_t> logit_row(trie.nodes().size(), -1);  // node -> row of its logits
  for (std::size_t i = 0; i < trie.nodes().size(); ++i) {
    const TokenTrie::Node& node = trie.nodes()[i];
    batch.tokens.push_back(node.token);
    batch.positions.push_back(n_prompt + node.depth);
    batch.parents.push_back(node.parent);
    if (node.has_children) {
      logit_row[i] = static_cast<std::int32_t>(batch.logit_rows.size());
      batch.logit_rows.push_back(i);
    }
  }
  const std::span<const float> logits = run_after_prompt(batch);

  // log p(token | parent) = logits_parent[token] - log Σ exp(logits_parent)
  const std::size_t n_vocab = model_->config().n_vocab;
  std::vector<double> log_norm(batch.logit_rows.size());
  for (std::size_t r = 0; r < log_norm.size(); ++r) log_norm[r] = log_sum_exp(&logits[r * n_vocab], n_vocab);
  const double prompt_log_norm = log_sum_exp(last_logits_.data(), n_vocab);
  std::vector<double> logit(trie.nodes().size()), parent_log_norm(trie.nodes().size());
  for (std::size_t i = 0; i < trie.nodes().size(); ++i) {
    const TokenTrie::Node& node = trie.nodes()[i];
    const auto token = static_cast<std::size_t>(node.token);
    if (node.parent < 0) {
      logit[i] = last_logits_[token];
      parent_log_norm[i] = prompt_log_norm;
    } else {
      const auto row = static_cast<std::size_t>(logit_row[static_cast<std::size_t>(node.parent)]);
      logit[i] = logits[row * n_vocab + token];
      parent_log_norm[i] = log_norm[row];
    }
  }

  std::vector<CandidateScore> scores(candidates.size());
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    for (std::size_t node : trie.path(c)) {
      scores[c].sum_logprob += logit[node] - parent_log_norm[node];
    }
    scores[c].tokens = candidates[c].size();
    scores[c].mean_logprob = scores[c].sum_logprob / static_cast<double>(scores[c].tokens);
  }
  return scores;
}

std::vector<double> Session::score_among(std::span<const std::vector<Token>> candidates) {
  const TokenTrie trie = checked_trie(candidates);
  const std::vector<TokenTrie::Node>& nodes = trie.nodes();
  std::vector<std::size_t> children(nodes.size() + 1, 0);  // by parent + 1
  for (const TokenTrie::Node& node : nodes) ++children[static_cast<std::size_t>(node.parent + 1)];
  const auto branches = [&](std::size_t node) { return children[node + 1] >= 2; };

  // A token that is its parent's only child costs nothing, so the network runs only the nodes
  // at a branching or above one (whose keys and values the branching's logits read), and past
  // the last branching a candidate's tokens are never evaluated: with hundreds of skills that
  // share their words, a few nodes in ten.
  std::vector<bool> needed(nodes.size(), false);
  for (std::size_t i = nodes.size(); i-- > 0;) {
    needed[i] = needed[i] || branches(i);
    if (needed[i] && nodes[i].parent >= 0) needed[static_cast<std::size_t>(nodes[i].parent)] = true;
  }
  Batch batch;
  std::vector<std::int32_t> in_batch(nodes.size(), -1), logit_row(nodes.size(), -1);
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    if (!needed[i]) continue;
    const TokenTrie::Node& node = nodes[i];
    in_batch[i] = static_cast<std::int32_t>(batch.tokens.size());
    batch.tokens.push_back(node.token);
    batch.positions.push_back(tokens_.size() + node.depth);
    batch.parents.push_back(node.parent < 0 ? -1 : in_batch[static_cast<std::size_t>(node.parent)]);
    if (branches(i)) {
      logit_row[i] = static_cast<std::int32_t>(batch.logit_rows.size());
      batch.logit_rows.push_back(static_cast<std::size_t>(in_batch[i]));
    }
  }
  const std::span<const float> logits = batch.tokens.empty() ? std::span<const float>() : run_after_prompt(batch);

  // log p(token | parent) renormalised among the parent's children, for the children of
  // branchings; 0 for every other node
  const std::size_t n_vocab = model_->config().n_vocab;
  std::vector<double> logit(nodes.size(), 0.0);
  std::vector<double> children_log_norm(nodes.size() + 1, -INFINITY);  // by parent + 1
  for (std::size_t i = 0; i < nodes.size(); ++i) {
    const std::int32_t parent = nodes[i].parent;
    if (children[static_cast<std::size_t>(parent + 1)] < 2) continue;
    const float* row = parent < 0
                           ? last_logits_.data()
                           : &logits[static_cast<std::size_t>(logit_row[static_cast<std::size_t>(parent)]) * n_vocab];
    logit[i] = row[static_cast<std::size_t>(nodes[i].token)];
    double& norm = children_log_norm[static_cast<std::size_t>(parent + 1)];
    const double max = std::max(norm, logit[i]);
    norm = max + std::log(std::exp(norm - max) + std::exp(logit[i] - max));
  }
  std::vector<double> scores(candidates.size(), 0.0);
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    for (std::size_t node : trie.path(c)) {
      const auto parent = static_cast<std::size_t>(nodes[node].parent + 1);
      if (children[parent] >= 2) scores[c] += logit[node] - children_log_norm[parent];
    }
  }
  return scores;
}

Session::Predictions Session::predict(std::span<const Token> continuation) {
  if (tokens_.empty()) throw LmError("predict: no prompt to continue (set_prompt first)");
  if (continuation.empty()) throw LmError("predict: an empty continuation");
  check_tokens(continuation, "predict");
  const std::size_t n_prompt = tokens_.size();
  if (n_prompt + continuation.size() > n_ctx_) {
    throw LmError("predict: a continuation of " + std::to_string(continuation.size()) + " tokens after the prompt of " +
                  std::to_string(n_prompt) + " does not fit the context of " + std::to_string(n_ctx_));
  }
  Predictions out;
  out.features.assign(last_features_.begin(), last_features_.end());
  out.logits.assign(last_logits_.begin(), last_logits_.end());
  if (continuation.size() > 1) {
    const std::span<const float> logits =
        run_after_prompt(Batch::sequence(continuation.first(continuation.size() - 1), n_prompt, true));
    out.features.insert(out.features.end(), pass_->features().begin(), pass_->features().end());
    out.logits.insert(out.logits.end(), logits.begin(), logits.end());
  }
  return out;
}

}  // namespace saycan::lm
