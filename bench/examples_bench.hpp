#pragma once
// What examples_bench.cpp shares with the per-example benchmark files CMake
// configures from header_bench.cpp.in (one per generated header).

#include <benchmark/benchmark.h>

#include <map>
#include <string>
#include <vector>

namespace bench {

/// One of fuzzylite's examples: its inputs, fuzzylite's .fld grid, fed in order.
struct Points {
  std::vector<std::vector<double>> rows;
};

using HeaderBenchmark = void (*)(benchmark::State&, const Points*);

struct HeaderBenchmarks {
  HeaderBenchmark scalar = nullptr;  ///< one evaluate() per iteration, the rows in order on one State
  HeaderBenchmark batch = nullptr;   ///< the structure-of-arrays form on all rows per iteration; items: states
};

/// Keyed by the example's name as examples_bench prints it ("mamdani.Laundry").
std::map<std::string, HeaderBenchmarks>& header_benchmarks();

struct RegisterHeader {
  RegisterHeader(const char* example, HeaderBenchmark scalar, HeaderBenchmark batch) { header_benchmarks()[example] = {scalar, batch}; }
};

}  // namespace bench
