// shipfit_bench: Google Benchmark timings of the hot paths (docs/performance.md).
//   BM_MarinerTurn35: 700 s turning circle of the shipped Mariner, Dormand-Prince, rtol 1e-6,
//                     no file output.
#include <benchmark/benchmark.h>

#include "shipfit/coefficients/database.h"
#include "shipfit/manoeuvres/simulate.h"

namespace shipfit {
namespace {

AbkowitzModel LoadMariner() {
  const Database db = ReadDatabase(std::string(SHIPFIT_SOURCE_DIR) + "/coefficients/mariner.xml");
  const Ship& ship = db.FindShip("");
  return AbkowitzModel::Build(ship, ship.FindSet(""), ModelOptions());
}

void BM_MarinerTurn35(benchmark::State& state) {
  const AbkowitzModel model = LoadMariner();
  const ManoeuvreSpec turn = ManoeuvreSpec::Parse("turn:35");
  SimulationConfig config;
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = 1e-6;
  config.duration = 700.0;
  config.store = false;
  long steps = 0;
  for (auto _ : state) {
    const SimulationStatus status = Simulate(model, turn, config, nullptr);
    benchmark::DoNotOptimize(status.time);
    steps = status.statistics.steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_MarinerTurn35)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace shipfit

BENCHMARK_MAIN();
