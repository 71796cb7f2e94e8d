// llama_peer: llama.cpp, through its C API alone, run on the same model and the same token ids
// as our engine, so that `saycan bench lm` and the peer tests can hold ours against it. It reads
// token ids, never text: both sides then see exactly the same input, whatever the tokenizers do.
//
//   llama_peer logits MODEL TOKEN...
//       {"n_vocab": V, "tokens": [...], "logits": [[V floats] per token]}
//       every position's logits from one batch over an empty cache; f32 KV cache and no flash
//       attention, so that an f32 model is computed in f32 throughout.
//   llama_peer bench MODEL --prompt-tokens FILE --candidates FILE [--threads T] [--repeats N]
//                    [--naive-repeats N]
//       FILE of the prompt: token ids separated by white space; of the candidates: one line of
//       token ids per candidate. Prints per-repeat timings of prompt processing, of scoring all
//       candidates as parallel sequences over the cached prompt (batched) and of re-decoding
//       prompt + candidate for each candidate (naive), and each candidate's sum of log-probs.
//       llama.cpp's default context settings otherwise (f16 KV cache, flash attention auto).
//
// Exits 0 on success, 2 on a usage error, 1 on any other failure, with one line on stderr.
#include "bench/resident_memory.hpp"

#include <llama.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <charconv>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <numeric>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using Clock = std::chrono::steady_clock;

class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

constexpr const char* kUsage =
    "usage: llama_peer logits MODEL TOKEN...\n"
    "       llama_peer bench MODEL --prompt-tokens FILE --candidates FILE [--threads T] [--repeats N] [--naive-repeats "
    "N]\n";

// llama.cpp reports loading and context details at info level; only its errors reach stderr.
void log_errors_only(ggml_log_level level, const char* text, void* /*user_data*/) {
  static bool continuing_error = false;
  if (level != GGML_LOG_LEVEL_CONT) continuing_error = level == GGML_LOG_LEVEL_ERROR;
  if (continuing_error) std::fputs(text, stderr);
}

struct ModelDeleter {
  void operator()(llama_model* m) const { llama_model_free(m); }
};
struct ContextDeleter {
  void operator()(llama_context* c) const { llama_free(c); }
};
using ModelPtr = std::unique_ptr<llama_model, ModelDeleter>;
using ContextPtr = std::unique_ptr<llama_context, ContextDeleter>;

// One llama_batch, freed with the object.
class Batch {
 public:
  Batch(int capacity, int max_sequences) : batch_(llama_batch_init(capacity, 0, max_sequences)), capacity_(capacity) {}
  ~Batch() { llama_batch_free(batch_); }
  Batch(const Batch&) = delete;
  Batch& operator=(const Batch&) = delete;

  void clear() { batch_.n_tokens = 0; }
  // Appends `token` at `pos` of sequence `seq`; returns its index in the batch.
  int add(llama_token token, llama_pos pos, llama_seq_id seq, bool output) {
    if (batch_.n_tokens >= capacity_)
      throw std::logic_error("batch of " + std::to_string(capacity_) + " tokens is full");
    const int i = batch_.n_tokens++;
    batch_.token[i] = token;
    batch_.pos[i] = pos;
    batch_.n_seq_id[i] = 1;
    batch_.seq_id[i][0] = seq;
    batch_.logits[i] = output ? 1 : 0;
    return i;
  }
  const llama_batch& get() const { return batch_; }

 private:
  llama_batch batch_;
  int capacity_;
};

ModelPtr load_model(const std::string& path) {
  llama_model_params params = llama_model_default_params();
  params.n_gpu_layers = 0;
  ModelPtr model(llama_model_load_from_file(path.c_str(), params));
  if (!model) throw std::runtime_error(path + ": llama.cpp could not load the model");
  return model;
}

ContextPtr make_context(llama_model& model, llama_context_params params) {
  ContextPtr ctx(llama_init_from_model(&model, params));
  if (!ctx)
    throw std::runtime_error("llama.cpp could not create a context of " + std::to_string(params.n_ctx) + " tokens");
  return ctx;
}

void decode(llama_context& ctx, const Batch& batch) {
  if (const int status = llama_decode(&ctx, batch.get()); status != 0) {
    throw std::runtime_error("llama_decode of " + std::to_string(batch.get().n_tokens) + " tokens failed with status " +
                             std::to_string(status));
  }
  llama_synchronize(&ctx);
}

int n_vocab(const llama_model& model) { return llama_vocab_n_tokens(llama_model_get_vocab(&model)); }

llama_token parse_token(std::string_view word, int vocab_size, const std::string& where) {
  llama_token t = 0;
  const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), t);
  if (ec != std::errc() || end != word.data() + word.size())
    throw std::runtime_error(where + ": '" + std::string(word) + "' is not a token id");
  if (t < 0 || t >= vocab_size) {
    throw std::runtime_error(where + ": token " + std::to_string(t) + " is outside the vocabulary of " +
                             std::to_string(vocab_size));
  }
  return t;
}

std::vector<llama_token> parse_tokens(const std::string& line, int vocab_size, const std::string& where) {
  std::istringstream words(line);
  std::vector<llama_token> out;
  for (std::string w; words >> w;) out.push_back(parse_token(w, vocab_size, where));
  return out;
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open");
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// log p(token) under the distribution of one row of logits, in double.
double log_prob(const float* logits, int vocab_size, llama_token token) {
  const float top = *std::max_element(logits, logits + vocab_size);
  double sum = 0.0;
  for (int v = 0; v < vocab_size; ++v) sum += std::exp(static_cast<double>(logits[v]) - top);
  return static_cast<double>(logits[token]) - top - std::log(sum);
}

double ms_since(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

int run_logits(const std::vector<std::string>& args) {
  if (args.size() < 2) throw UsageError("logits needs a model and at least one token");
  auto model = load_model(args[0]);
  const int vocab_size = n_vocab(*model);
  std::vector<llama_token> tokens;
  for (std::size_t i = 1; i < args.size(); ++i)
    tokens.push_back(parse_token(args[i], vocab_size, "token " + std::to_string(i)));
  const int n = static_cast<int>(tokens.size());

  llama_context_params params = llama_context_default_params();
  params.n_ctx = static_cast<std::uint32_t>(n);
  params.n_batch = params.n_ubatch = static_cast<std::uint32_t>(n);
  params.n_threads = params.n_threads_batch = 2;
  params.type_k = params.type_v = GGML_TYPE_F32;
  params.flash_attn_type = LLAMA_FLASH_ATTN_TYPE_DISABLED;
  auto ctx = make_context(*model, params);

  Batch batch(n, 1);
  for (int i = 0; i < n; ++i) batch.add(tokens[static_cast<std::size_t>(i)], i, 0, true);
  decode(*ctx, batch);

  // Written by hand: shortest round-trip floats keep a 150k-token vocabulary's rows small.
  std::string out = "{\"n_vocab\": " + std::to_string(vocab_size) + ", \"tokens\": [";
  for (int i = 0; i < n; ++i) out += (i ? ", " : "") + std::to_string(tokens[static_cast<std::size_t>(i)]);
  out += "], \"logits\": [";
  char number[32];
  for (int i = 0; i < n; ++i) {
    const float* row = llama_get_logits_ith(ctx.get(), i);
    if (row == nullptr) throw std::runtime_error("llama.cpp gave no logits for position " + std::to_string(i));
    out += i ? ",\n[" : "\n[";
    for (int v = 0; v < vocab_size; ++v) {
      if (!std::isfinite(row[v]))
        throw std::runtime_error("llama.cpp gave a non-finite logit at position " + std::to_string(i));
      const auto end = std::to_chars(number, number + sizeof number, row[v]).ptr;
      if (v) out += ',';
      out.append(number, end);
    }
    out += ']';
  }
  out += "]}\n";
  std::fwrite(out.data(), 1, out.size(), stdout);
  return 0;
}

struct BenchOptions {
  std::string model;
  std::string prompt_file;
  std::string candidates_file;
  int threads = 2;
  int repeats = 5;
  int naive_repeats = -1;  // as many as `repeats` unless given
};

BenchOptions parse_bench(const std::vector<std::string>& args) {
  BenchOptions o;
  const auto positive = [](const std::string& name, const std::string& value) {
    int v = 0;
    const auto [end, ec] = std::from_chars(value.data(), value.data() + value.size(), v);
    if (ec != std::errc() || end != value.data() + value.size() || v < 1)
      throw UsageError(name + " expects a whole number >= 1, got '" + value + "'");
    return v;
  };
  for (std::size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a.rfind("--", 0) != 0) {
      if (!o.model.empty()) throw UsageError("unexpected argument '" + a + "'");
      o.model = a;
      continue;
    }
    if (i + 1 >= args.size()) throw UsageError(a + " needs a value");
    const std::string& v = args[++i];
    if (a == "--prompt-tokens") o.prompt_file = v;
    else if (a == "--candidates") o.candidates_file = v;
    else if (a == "--threads") o.threads = positive(a, v);
    else if (a == "--repeats") o.repeats = positive(a, v);
    else if (a == "--naive-repeats") o.naive_repeats = positive(a, v);
    else throw UsageError("unknown option " + a);
  }
  if (o.model.empty() || o.prompt_file.empty() || o.candidates_file.empty())
    throw UsageError("bench needs MODEL, --prompt-tokens and --candidates");
  if (o.naive_repeats < 0) o.naive_repeats = o.repeats;
  return o;
}

int run_bench(const std::vector<std::string>& args) {
  const BenchOptions o = parse_bench(args);
  auto model = load_model(o.model);
  const int vocab_size = n_vocab(*model);

  const auto prompt = parse_tokens(read_file(o.prompt_file), vocab_size, o.prompt_file);
  if (prompt.empty()) throw std::runtime_error(o.prompt_file + ": no prompt tokens");
  std::vector<std::vector<llama_token>> candidates;
  {
    std::istringstream lines(read_file(o.candidates_file));
    int line_number = 0;
    for (std::string line; std::getline(lines, line);) {
      ++line_number;
      const std::string where = o.candidates_file + ":" + std::to_string(line_number);
      candidates.push_back(parse_tokens(line, vocab_size, where));
      if (candidates.back().empty()) throw std::runtime_error(where + ": a candidate without tokens");
    }
  }
  if (candidates.empty()) throw std::runtime_error(o.candidates_file + ": no candidates");
  const int n_prompt = static_cast<int>(prompt.size());
  const int n_candidates = static_cast<int>(candidates.size());
  std::size_t longest = 0, candidate_tokens = 0;
  for (const auto& c : candidates) {
    longest = std::max(longest, c.size());
    candidate_tokens += c.size();
  }
  // Sequence 0 holds the prompt; candidate k is sequence k + 1.
  if (n_candidates + 1 > static_cast<int>(llama_max_parallel_sequences())) {
    throw std::runtime_error(std::to_string(n_candidates) + " candidates: llama.cpp runs at most " +
                             std::to_string(llama_max_parallel_sequences() - 1) + " beside the prompt");
  }

  // One unified KV cache: the candidates' sequences share the prompt's cells (the layout
  // llama.cpp recommends for a long shared prefix), so it holds the prompt and every candidate
  // token. Batches are one ubatch each, so "one batch" is one graph evaluation.
  const int batch_tokens = static_cast<int>(std::max<std::size_t>(n_prompt + longest, candidate_tokens));
  llama_context_params params = llama_context_default_params();
  params.n_ctx = static_cast<std::uint32_t>(n_prompt + static_cast<int>(candidate_tokens));
  params.n_batch = params.n_ubatch = static_cast<std::uint32_t>(std::max(512, batch_tokens));
  params.n_seq_max = static_cast<std::uint32_t>(n_candidates + 1);
  params.n_outputs_max_per_seq = 0;
  params.kv_unified = true;
  params.n_threads = params.n_threads_batch = o.threads;
  auto ctx = make_context(*model, params);
  llama_memory_t memory = llama_get_memory(ctx.get());
  Batch batch(static_cast<int>(params.n_batch), 1);

  const auto decode_prompt = [&] {
    llama_memory_clear(memory, false);
    batch.clear();
    for (int i = 0; i < n_prompt; ++i) batch.add(prompt[static_cast<std::size_t>(i)], i, 0, i + 1 == n_prompt);
    decode(*ctx, batch);
  };

  // (a) prompt processing from an empty cache; the first run warms up and is not counted.
  std::vector<double> prompt_tokens_per_s;
  for (int r = 0; r <= o.repeats; ++r) {
    const auto t0 = Clock::now();
    decode_prompt();
    const double ms = ms_since(t0);
    if (r > 0) prompt_tokens_per_s.push_back(n_prompt / (ms / 1000.0));
  }

  // (b) batched: the prompt decoded once into sequence 0, copied to every candidate's sequence,
  // all candidates' tokens decoded as parallel sequences in one batch.
  decode_prompt();
  const float* prompt_last = llama_get_logits_ith(ctx.get(), -1);
  const std::vector<float> after_prompt(prompt_last, prompt_last + vocab_size);
  std::vector<double> batched_ms;
  std::vector<double> batched_sums(candidates.size());
  for (int r = 0; r <= o.repeats; ++r) {
    const auto t0 = Clock::now();
    batch.clear();
    std::vector<std::vector<int>> rows(candidates.size());  // batch index of each token with an output
    for (int k = 0; k < n_candidates; ++k) {
      llama_memory_seq_cp(memory, 0, k + 1, -1, -1);
      const auto& c = candidates[static_cast<std::size_t>(k)];
      for (std::size_t j = 0; j < c.size(); ++j) {
        // A token's logits predict the next one; the last token's are not needed.
        const bool output = j + 1 < c.size();
        const int index = batch.add(c[j], n_prompt + static_cast<int>(j), k + 1, output);
        if (output) rows[static_cast<std::size_t>(k)].push_back(index);
      }
    }
    decode(*ctx, batch);
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const auto& c = candidates[k];
      double sum = log_prob(after_prompt.data(), vocab_size, c[0]);
      for (std::size_t j = 1; j < c.size(); ++j)
        sum += log_prob(llama_get_logits_ith(ctx.get(), rows[k][j - 1]), vocab_size, c[j]);
      batched_sums[k] = sum;
    }
    const double ms = ms_since(t0);
    if (r > 0) batched_ms.push_back(ms);
    for (int k = 0; k < n_candidates; ++k) llama_memory_seq_rm(memory, k + 1, -1, -1);
  }

  // (c) naive: for each candidate, clear the cache and decode prompt + candidate.
  std::vector<double> naive_ms;
  std::vector<double> naive_sums(candidates.size());
  for (int r = 0; r < o.naive_repeats; ++r) {
    const auto t0 = Clock::now();
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      const auto& c = candidates[k];
      llama_memory_clear(memory, false);
      batch.clear();
      for (int i = 0; i < n_prompt; ++i) batch.add(prompt[static_cast<std::size_t>(i)], i, 0, i + 1 == n_prompt);
      for (std::size_t j = 0; j + 1 < c.size(); ++j) batch.add(c[j], n_prompt + static_cast<int>(j), 0, true);
      decode(*ctx, batch);
      double sum = 0.0;
      for (std::size_t j = 0; j < c.size(); ++j) {
        sum += log_prob(llama_get_logits_ith(ctx.get(), n_prompt - 1 + static_cast<int>(j)), vocab_size, c[j]);
      }
      naive_sums[k] = sum;
    }
    naive_ms.push_back(ms_since(t0));
  }

  const nlohmann::json out = {
      {"n_vocab", vocab_size},
      {"threads", o.threads},
      {"prompt_tokens", n_prompt},
      {"candidates", n_candidates},
      {"candidate_tokens", candidate_tokens},
      {"prompt_tokens_per_s_runs", prompt_tokens_per_s},
      {"score_step_ms_batched_runs", batched_ms},
      {"score_step_ms_naive_runs", naive_ms},
      {"sum_logprob_batched", batched_sums},
      {"sum_logprob_naive", naive_sums},
      {"rss_mb", saycan::bench::resident_memory_mb()},
  };
  std::cout << out.dump(2) << "\n";
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> words(argv + 1, argv + argc);
  if (words.empty() || words[0] == "--help" || words[0] == "-h") {
    (words.empty() ? std::cerr : std::cout) << kUsage;
    return words.empty() ? 2 : 0;
  }
  llama_log_set(log_errors_only, nullptr);
  llama_backend_init();
  int status = 1;
  try {
    const std::vector<std::string> rest(words.begin() + 1, words.end());
    if (words[0] == "logits") status = run_logits(rest);
    else if (words[0] == "bench") status = run_bench(rest);
    else throw UsageError("unknown mode '" + words[0] + "'");
  } catch (const UsageError& e) {
    std::cerr << "llama_peer: " << e.what() << "\n" << kUsage;
    status = 2;
  } catch (const std::exception& e) {
    std::cerr << "llama_peer: " << e.what() << "\n";
    status = 1;
  }
  llama_backend_free();
  return status;
}
