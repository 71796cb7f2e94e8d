# saycan_lm: the embedded language model: the GGUF reader (mapped file, metadata, tensor
# infos, dequantisation) and transformer inference. Knows nothing of robots.
set(SAYCAN_LM_SOURCES
  mapped_file.cpp
  ggml_type.cpp
  gguf_value.cpp
  gguf_file.cpp
  dequantize.cpp
  dequantize_k.cpp
)
# Tokenizers: SentencePiece-style and byte-level BPE from the GGUF metadata, as llama.cpp.
set(SAYCAN_LM_TOKENIZER_SOURCES
  utf8.cpp
  unicode_data.cpp
  byte_level.cpp
  pre_tokenizer.cpp
  vocabulary.cpp
  special_tokens.cpp
  spm_encoder.cpp
  bpe_encoder.cpp
  detokenize.cpp
  tokenizer.cpp
)
# Transformer inference: hyperparameters, weights, the forward pass over a KV cache, sessions
# and prefix-shared candidate scoring.
set(SAYCAN_LM_INFERENCE_SOURCES
  model_config.cpp
  activation_quantizer.cpp
  weight_packing.cpp
  kernel_choice.cpp
  integer_kernel_scalar.cpp
  integer_kernel_avx2.cpp
  integer_kernel_avx512.cpp
  weight_matrix.cpp
  model_weights.cpp
  transformer.cpp
  thread_pool.cpp
  forward_pass.cpp
  gelu.cpp
  token_trie.cpp
  session.cpp
  language_model.cpp
  text_scorer.cpp
  output_rows.cpp
)
add_library(saycan_lm ${SAYCAN_LM_SOURCES} ${SAYCAN_LM_TOKENIZER_SOURCES} ${SAYCAN_LM_INFERENCE_SOURCES})
target_include_directories(saycan_lm PUBLIC ${SAYCAN_SOURCE_ROOT})
find_package(Threads REQUIRED)
target_link_libraries(saycan_lm PUBLIC saycan_base Eigen3::Eigen Threads::Threads)
# Inference is compiled for the building machine's vector instructions (AVX2, AVX-512), as
# llama.cpp is by default; lm/eigen.hpp keeps Eigen's kernels apart from the other parts'.
# Turn it off for a binary that must run on other x86-64 machines.
option(SAYCAN_LM_NATIVE "Compile lm/ for the building machine's CPU (-march=native)" ON)
if(SAYCAN_LM_NATIVE)
  include(CheckCXXCompilerFlag)
  check_cxx_compiler_flag(-march=native SAYCAN_LM_HAS_MARCH_NATIVE)
  if(SAYCAN_LM_HAS_MARCH_NATIVE)
    target_compile_options(saycan_lm PRIVATE -march=native)
  endif()
endif()
# The integer kernels for AVX2 and AVX-512 are compiled for those alone, whatever the rest is
# compiled for, and chosen at run time (lm/kernel_choice.cpp). The kernels and the activations'
# quantisation round every float operation on its own, so that every kernel gives the same bits
# and the activations are rounded as ggml rounds them.
set_source_files_properties(integer_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma;-ffp-contract=off")
set_source_files_properties(integer_kernel_avx512.cpp PROPERTIES
  COMPILE_OPTIONS "-mavx512f;-mavx512bw;-mavx512vl;-mavx512vnni;-mfma;-ffp-contract=off")
set_source_files_properties(integer_kernel_scalar.cpp activation_quantizer.cpp PROPERTIES COMPILE_OPTIONS "-ffp-contract=off")

# libFuzzer target for the GGUF reader and the vocabulary, config and weights layers above
# it. It compiles lm/'s sources itself so they get the fuzzer's coverage instrumentation.
if(SAYCAN_BUILD_FUZZERS)
  set(SAYCAN_LM_FUZZED_SOURCES ${SAYCAN_LM_SOURCES} ${SAYCAN_LM_TOKENIZER_SOURCES} ${SAYCAN_LM_INFERENCE_SOURCES})
  list(TRANSFORM SAYCAN_LM_FUZZED_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
  add_executable(gguf_fuzzer fuzz/gguf_fuzzer.cpp ${SAYCAN_LM_FUZZED_SOURCES})
  target_include_directories(gguf_fuzzer PRIVATE ${SAYCAN_SOURCE_ROOT})
  target_link_libraries(gguf_fuzzer PRIVATE Eigen3::Eigen Threads::Threads)
  target_compile_options(gguf_fuzzer PRIVATE -g -O1)
  target_link_options(gguf_fuzzer PRIVATE -fsanitize=fuzzer)
endif()
