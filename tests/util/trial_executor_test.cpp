// The trial executor without mpirun (its MPI side: tests/cli/mpi_tune_test.cpp): a thread pool
// that runs the trial function here, and trials as bytes that read back bit for bit.

#include "nidplan/util/trial_executor.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdint>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

#include "nidplan/util/bytes.h"

namespace nidplan::util {
namespace {

TEST(TrialBytes, NumbersAndTextsReadBackBitForBit) {
  const double awkward[] = {0.1, -0.0, 1e-310, std::numeric_limits<double>::max(),
                            std::nextafter(1.0, 2.0)};
  ByteWriter w;
  for (double v : awkward)
    w.put(v);
  w.put(std::uint64_t{0xFEEDFACECAFEBEEFull}).put(std::string("a\0b", 3)).put(std::uint8_t{7});
  ByteReader r(w.bytes());
  for (double v : awkward) {
    const double back = r.get<double>();
    EXPECT_EQ(std::signbit(back), std::signbit(v));
    EXPECT_EQ(back, v);
  }
  EXPECT_EQ(r.get<std::uint64_t>(), 0xFEEDFACECAFEBEEFull);
  EXPECT_EQ(r.text(), std::string("a\0b", 3));
  EXPECT_EQ(r.get<std::uint8_t>(), 7);
  EXPECT_TRUE(r.done());
}

TEST(TrialBytes, ReadingPastTheEndIsAnError) {
  ByteWriter w;
  w.put(std::uint32_t{1});
  ByteReader r(w.bytes());
  EXPECT_THROW(r.get<double>(), std::runtime_error);
  ByteWriter t;
  t.put(std::uint64_t{1000}).put(std::uint8_t{1});  // a text's length beyond the bytes
  ByteReader rt(t.bytes());
  EXPECT_THROW(rt.text(), std::runtime_error);
}

TEST(TrialExecutor, WithoutMpirunTheTrialsRunInThisProcessOnItsThreads) {
  ASSERT_EQ(std::getenv("OMPI_COMM_WORLD_SIZE"), nullptr) << "run these without mpirun";
  EXPECT_EQ(clusterSize(), 1);
  EXPECT_FALSE(isClusterWorker());
  std::atomic<int> calls{0};
  auto e = makeTrialExecutor(3, [&](const std::string& t) {
    ++calls;
    return t + t;
  });
  ASSERT_NE(e, nullptr);
  EXPECT_EQ(e->size(), 3u);
  std::vector<std::string> out(50);
  e->parallelFor(out.size(), [&](std::size_t i) { out[i] = e->run(std::to_string(i)); });
  for (std::size_t i = 0; i < out.size(); ++i)
    EXPECT_EQ(out[i], std::to_string(i) + std::to_string(i));
  EXPECT_EQ(calls, 50);
}

TEST(TrialExecutor, ATrialThatThrowsFailsTheLoop) {
  auto e = makeTrialExecutor(2, [](const std::string& t) -> std::string {
    if (t == "bad")
      throw std::runtime_error("no such trial");
    return t;
  });
  EXPECT_THROW(e->parallelFor(4, [&](std::size_t i) { e->run(i == 2 ? "bad" : "good"); }),
               std::runtime_error);
}

TEST(TrialExecutor, ALocalLoopsExecutorRunsNoTrial) {
  auto e = makeLocalExecutor(2);
  std::vector<int> seen(10, 0);
  e->parallelFor(seen.size(), [&](std::size_t i) { seen[i] = 1; });
  EXPECT_EQ(std::count(seen.begin(), seen.end(), 1), 10);
  EXPECT_THROW(e->run("x"), std::logic_error);
}

}  // namespace
}  // namespace nidplan::util
