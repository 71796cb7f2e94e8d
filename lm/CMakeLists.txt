# saycan_lm: the embedded language model. So far: the GGUF reader (mapped file, metadata,
# tensor infos, dequantisation). Knows nothing of robots.
set(SAYCAN_LM_SOURCES
  mapped_file.cpp
  ggml_type.cpp
  gguf_value.cpp
  gguf_file.cpp
  dequantize.cpp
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
add_library(saycan_lm ${SAYCAN_LM_SOURCES} ${SAYCAN_LM_TOKENIZER_SOURCES})
target_include_directories(saycan_lm PUBLIC ${SAYCAN_SOURCE_ROOT})
target_link_libraries(saycan_lm PUBLIC Eigen3::Eigen)

# libFuzzer target for the GGUF reader. It compiles the reader's sources itself so they get
# the fuzzer's coverage instrumentation; it needs clang (and libclang-rt-<version>-dev).
option(SAYCAN_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(SAYCAN_BUILD_FUZZERS)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    list(TRANSFORM SAYCAN_LM_SOURCES PREPEND ${CMAKE_CURRENT_SOURCE_DIR}/)
    add_executable(gguf_fuzzer fuzz/gguf_fuzzer.cpp ${SAYCAN_LM_SOURCES})
    target_include_directories(gguf_fuzzer PRIVATE ${SAYCAN_SOURCE_ROOT})
    target_compile_options(gguf_fuzzer PRIVATE -g -O1 -fsanitize=fuzzer,address,undefined
                           -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
    target_link_options(gguf_fuzzer PRIVATE -fsanitize=fuzzer,address,undefined)
  else()
    message(WARNING "SAYCAN_BUILD_FUZZERS needs clang (CMAKE_CXX_COMPILER=clang++); no fuzzers built")
  endif()
endif()
