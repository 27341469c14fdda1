#pragma once
// main() of the google-benchmark programs: benchmark's own flags (--help, --benchmark_filter,
// ...), and exit code 2 for one it does not know, as the other bench programs' bad options.

#include <benchmark/benchmark.h>

namespace nidplan::bench {

inline int runBenchmarks(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv))
    return 2;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}

}  // namespace nidplan::bench
