// A benchmark line's success predicate nests within limits: not or all nested 10^5 deep
// overflowed the stack in the predicate parser, and is now refused by the JSON depth limit;
// nesting within the JSON limit but past the predicate's is refused naming that one. A FIFO
// given as the benchmark file is refused without blocking.
#include "planner/benchmark_error.hpp"
#include "planner/benchmark_file.hpp"
#include "support/fifo.hpp"
#include "support/shipped_kitchen.hpp"
#include "support/temp_dir.hpp"

#include <gtest/gtest.h>

using namespace saycan;
using saycan::test::Fifo;
using saycan::test::seconds_since;
using saycan::test::shipped_scene;
using saycan::test::TempDir;

namespace {

// {"not": {"not": ... {"holding": "apple"} ...}}, `depth` predicates in all.
std::string nots(std::size_t depth) {
  std::string p = "{\"holding\": \"apple\"}";
  for (std::size_t i = 1; i < depth; ++i) p = "{\"not\": " + p + "}";
  return p;
}

// {"all": [{"all": [ ... {"holding": "apple"} ... ]}]}, built without copying the whole each time.
std::string alls(std::size_t depth) {
  std::string p;
  for (std::size_t i = 1; i < depth; ++i) p += "{\"all\": [";
  p += "{\"holding\": \"apple\"}";
  for (std::size_t i = 1; i < depth; ++i) p += "]}";
  return p;
}

std::string error_of(const TempDir& dir, const std::string& success) {
  const auto file =
      dir.write("bench.jsonl",
                "{\"id\": \"x\", \"family\": \"f\", \"instruction\": \"hold it\", \"success\": " + success + "}\n");
  try {
    planner::read_benchmark(file, shipped_scene());
  } catch (const planner::BenchmarkError& e) {
    EXPECT_NE(std::string(e.what()).find(file.string() + ":1:"), std::string::npos)
        << "does not name the line: " << e.what();
    return e.what();
  }
  ADD_FAILURE() << "read without error";
  return "";
}

TEST(PredicateLimits, NotAndAllNested100000DeepAreRefusedNamingTheJsonLimit) {
  TempDir dir;
  std::string deep_not;
  for (int i = 0; i < 100000; ++i) deep_not += "{\"not\": ";
  deep_not += "{\"holding\": \"apple\"}" + std::string(100000, '}');
  const auto start = std::chrono::steady_clock::now();
  EXPECT_NE(error_of(dir, deep_not).find("nested more than 64 deep (the limit for JSON)"), std::string::npos);
  EXPECT_NE(error_of(dir, alls(100000)).find("nested more than 64 deep (the limit for JSON)"), std::string::npos);
  EXPECT_LT(seconds_since(start), 10.0);
}

TEST(PredicateLimits, NestingPastThePredicateLimitIsRefusedNamingIt) {
  TempDir dir;
  const std::string why = error_of(dir, nots(33));
  EXPECT_NE(why.find("predicates nested more than 32 deep (the limit for a success predicate)"), std::string::npos)
      << why;
  EXPECT_NE(why.find("success.not.not"), std::string::npos) << why;
}

TEST(PredicateLimits, NestingAtThePredicateLimitIsRead) {
  TempDir dir;
  const auto file =
      dir.write("bench.jsonl",
                "{\"id\": \"x\", \"family\": \"f\", \"instruction\": \"hold it\", \"success\": " + nots(32) + "}\n");
  const auto read = planner::read_benchmark(file, shipped_scene());
  ASSERT_EQ(read.size(), 1u);
  sim::SymbolicState holding;
  holding.holding = "apple";
  // 31 nots around "holding the apple": it holds when the apple is not held.
  EXPECT_FALSE(read[0].success.holds(holding));
  EXPECT_TRUE(read[0].success.holds(sim::SymbolicState{}));
}

TEST(PredicateLimits, AFifoIsRefusedWithoutBlocking) {
  TempDir dir;
  const Fifo fifo(dir / "bench.jsonl");
  const auto start = std::chrono::steady_clock::now();
  try {
    planner::read_benchmark(fifo.path(), shipped_scene());
    ADD_FAILURE() << "read a FIFO";
  } catch (const planner::BenchmarkError& e) {
    EXPECT_NE(std::string(e.what()).find("a FIFO, not a regular file"), std::string::npos) << e.what();
  }
  EXPECT_LT(seconds_since(start), 3.0);
}

}  // namespace
