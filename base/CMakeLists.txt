# saycan_base: the few helpers beneath every part, which sim/ and lm/, beside each other, both
# use: the bounded little-endian byte reader (a header), child processes and UTF-8 validation.
add_library(saycan_base child_process.cpp utf8.cpp)
target_include_directories(saycan_base PUBLIC ${SAYCAN_SOURCE_ROOT})
