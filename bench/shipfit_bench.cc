// shipfit_bench: Google Benchmark timings of the hot paths (docs/performance.md).
//   BM_MarinerTurn35: 700 s turning circle of the shipped Mariner, Dormand-Prince, rtol 1e-6,
//                     no file output.
//   BM_MarinerTurn35Run: the same turn as `shipfit simulate` and shipfit.simulate() in Python run it
//                     (RunManoeuvre: 1 s samples, the run file's comments, the characteristics
//                     and RUN.json); the reference of the Python overhead (bench/python_overhead.py).
//   BM_Kvlcc2Turn35:  120 s 35 deg turn of the KVLCC2 7 m MMG model, self-propelled (n = 11.85
//                     rps), Dormand-Prince rtol 1e-6, no file output; compared with the same
//                     equations under scipy solve_ivp RK45 rtol 1e-6 (bench/kvlcc2_scipy.py).
//   BM_EssoTurn35, BM_EssoCrashStop: the harbour family's Esso Osaka 3 m model (docs/harbour.md), 120 s
//                     from the steady approach at 8 rps: rudder 35 deg at n = 8 rps, and n = -8 rps with
//                     the rudder amidships, both inputs from t = 0 (as the peer runs them), Dormand-Prince
//                     rtol 1e-6, no file output; compared with the same equations and inputs under scipy
//                     solve_ivp RK45 rtol 1e-6 (bench/esso_osaka_scipy.py time).
//   BM_FitSeaTrials:  the README's sea-trial fit, five runs of trials/kvlcc2-sea (10 Hz, wind).
//   BM_FitHarbourRecords: nine synthetic 11-minute harbour records of the Esso Osaka 3 m model made like the
//                     real free-running ones (10 Hz, 59 400 samples; random rudder orders and revolution changes
//                     with astern phases; AR(1) noise of correlation 0.95), made by the harbour family with 20
//                     coefficients 8-15 % off the tank tests, and fitted from the tank-test set: multiple shooting
//                     over 5 s segments (/5; /2: 2 s segments) with the continuity sigma 0.02 of the noise (the
//                     default of multiple shooting alone), covariance (classic and robust) included; counters: iterations,
//                     converged, the largest relative error of the 20 and the largest error in robust standard
//                     errors, and the peak resident memory (MB; the process's, run it alone).
//   BM_Uncertainty10kTurns: Monte Carlo of 10 000 Mariner turning circles (turn:35 until complete,
//                     Dormand-Prince rtol 1e-6, sigma 5 % on every coefficient, 2 threads), with
//                     the characteristics of every sample; target <= 3 s.
#include <sys/resource.h>

#include <cstdio>
#include <cstdlib>
#include <random>

#include <benchmark/benchmark.h>

#include "shipfit/core/angles.h"
#include "shipfit/models/abkowitz_model.h"
#include "shipfit/coefficients/database.h"
#include "shipfit/manoeuvres/simulate.h"
#include <cmath>
#ifdef SHIPFIT_HAVE_identification
#include "shipfit/identification/identify.h"
#endif
#ifdef SHIPFIT_HAVE_analysis
#include "shipfit/analysis/uncertainty.h"
#endif
#ifdef SHIPFIT_HAVE_workflows
#include "shipfit/workflows/simulation.h"
#endif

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

#ifdef SHIPFIT_HAVE_workflows
void BM_MarinerTurn35Run(benchmark::State& state) {
  const Database db = ReadDatabase(std::string(SHIPFIT_SOURCE_DIR) + "/coefficients/mariner.xml");
  const Ship& ship = db.FindShip("");
  const CoefficientSet& set = ship.FindSet("");
  const std::shared_ptr<const Model> model = BuildModel(ship, set, ModelOptions());
  const ManoeuvreSpec turn = ManoeuvreSpec::Parse("turn:35");
  ManoeuvreRunOptions options;
  options.simulation.integrator.type = IntegratorType::kDormandPrince;
  options.simulation.integrator.tolerance = 1e-6;
  options.simulation.duration = 700.0;
  options.source = "coefficients/mariner.xml";
  for (auto _ : state) {
    ManoeuvreRunResult result;
    RunManoeuvre(ship, set, *model, turn, options, &result);
    benchmark::DoNotOptimize(result.run.t.data());
  }
}
BENCHMARK(BM_MarinerTurn35Run)->Unit(benchmark::kMicrosecond);
#endif

// The runs of bench/esso_osaka_scipy.py time, the same equations and inputs: 120 s from the steady approach at
// n = 8 rps with the rudder at 35 deg from t = 0 (the input, no servo: a rudder table taken as recorded), or
// with the propeller at -8 rps from t = 0 and the rudder amidships.
void EssoRun(benchmark::State& state, double rudder_deg, double n) {
  const Database db = ReadDatabase(std::string(SHIPFIT_SOURCE_DIR) + "/coefficients/esso-osaka.xml");
  const Ship& ship = db.FindShip("esso-osaka-3m");
  const std::shared_ptr<const Model> model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  ManoeuvreSpec spec;
  spec.type = ManoeuvreType::kRudderTable;
  spec.text = "rudder:(constant)";
  spec.table_t = {0.0, 120.0};
  spec.table_delta_deg = {rudder_deg, rudder_deg};
  SimulationConfig config;
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = 1e-6;
  config.duration = 120.0;
  config.store = false;
  config.rudder_as_recorded = true;
  config.inputs.n = InputChannel::Constant(n);
  ModelState<double> x0 = ModelState<double>::Zero();
  x0[kU] = 0.3163326254;  // the steady approach at 8 rps
  x0[kDelta] = rudder_deg * M_PI / 180.0;
  config.initial_state = x0;
  long steps = 0;
  for (auto _ : state) {
    const SimulationStatus status = Simulate(*model, spec, config, nullptr);
    benchmark::DoNotOptimize(status.time);
    steps = status.statistics.steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
}
void BM_EssoTurn35(benchmark::State& state) { EssoRun(state, 35.0, 8.0); }
void BM_EssoCrashStop(benchmark::State& state) { EssoRun(state, 0.0, -8.0); }
BENCHMARK(BM_EssoTurn35)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_EssoCrashStop)->Unit(benchmark::kMicrosecond);

void BM_Kvlcc2Turn35(benchmark::State& state) {
  const Database db = ReadDatabase(std::string(SHIPFIT_SOURCE_DIR) + "/coefficients/kvlcc2.xml");
  const Ship& ship = db.FindShip("kvlcc2-7m");
  const std::shared_ptr<const Model> model = BuildModel(ship, ship.FindSet(""), ModelOptions());
  const ManoeuvreSpec turn = ManoeuvreSpec::Parse("turn:35");
  SimulationConfig config;
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = 1e-6;
  config.duration = 120.0;
  config.store = false;
  config.inputs.SetSelfPropelled();
  long steps = 0;
  for (auto _ : state) {
    const SimulationStatus status = Simulate(*model, turn, config, nullptr);
    benchmark::DoNotOptimize(status.time);
    steps = status.statistics.steps;
  }
  state.counters["steps"] = static_cast<double>(steps);
}
BENCHMARK(BM_Kvlcc2Turn35)->Unit(benchmark::kMicrosecond);

#ifdef SHIPFIT_HAVE_identification
// 8 derivatives fitted to one 700 s noise-free 35 deg turn, starting 20 % off (single shooting,
// RK4 at 0.25 s under Jets, Levenberg-Marquardt with DENSE_QR).
void BM_FitMariner8(benchmark::State& state) {
  const AbkowitzModel model = LoadMariner();
  SimulationConfig config;
  config.integrator.tolerance = 1e-10;
  config.duration = 700.0;
  config.extra_channels = false;
  Trajectory run;
  Simulate(model, ManoeuvreSpec::Parse("turn:35"), config, &run);
  const std::vector<Trial> trials = {PrepareTrial("turn35", run)};
  FitConfig fit;
  fit.free = {"Yv", "Yr", "Nv", "Nr", "Yd", "Nd", "Yvvv", "Nvvr"};
  IdentificationOptions options;
  options.verbose = std::getenv("SHIPFIT_BENCH_VERBOSE") != nullptr;
  options.shooting = ShootingType::kSingle;
  std::vector<double> start = model.parameters();
  for (const auto& name : fit.free) start[static_cast<std::size_t>(model.IndexOf(name))] *= 1.2;
  int iterations = 0;
  bool converged = false;
  for (auto _ : state) {
    std::vector<double> p = start;
    IdentificationSummary summary;
    converged = Identify(model, trials, fit, options, &p, &summary);
    iterations = summary.iterations;
  }
  state.counters["iterations"] = iterations;
  state.counters["converged"] = converged ? 1 : 0;
}
BENCHMARK(BM_FitMariner8)->Unit(benchmark::kMillisecond);

// The sea-trial tutorial's fit (README) on five runs of the shipped synthetic set
// trials/kvlcc2-sea: Yv, Yr, Nv, Nr and the three wind coefficients of the KVLCC2 7 m MMG model,
// with the recorded wind and revolutions, a prior on each run's measured initial state, default
// (auto) shooting; start: trials/kvlcc2-sea/start.xml with the Isherwood wind coefficients that
// `shipfit fill` gives it.
void BM_FitSeaTrials(benchmark::State& state) {
  const std::string dir = std::string(SHIPFIT_SOURCE_DIR) + "/trials/kvlcc2-sea/";
  Database db = ReadDatabase(dir + "start.xml");
  Ship& ship = db.FindShip("");
  CoefficientSet& set = ship.FindSet("");
  for (const auto& [name, value] :
       {std::pair<const char*, double>{"wind_cx", 0.878532}, {"wind_cy", 0.744355}, {"wind_cn", 0.0669967}}) {
    Coefficient c;
    c.name = name;
    c.quantity = Quantity::FromValue(value);
    set.coefficients.push_back(c);
  }
  const std::shared_ptr<const Model> model = BuildModel(ship, set, ModelOptions());
  std::vector<Trial> trials;
  for (const char* run : {"turn+35", "zigzag+20", "turn-20", "zigzag-20", "turn-35"}) {
    const std::string file = dir + "imported/" + run + "-raw.csv";
    trials.push_back(PrepareTrial(file, ReadTrajectoryCsv(file)));
  }
  FitConfig fit;
  fit.free = {"Yv", "Yr", "Nv", "Nr", "wind_cx", "wind_cy", "wind_cn"};
  IdentificationOptions options;
  options.verbose = std::getenv("SHIPFIT_BENCH_VERBOSE") != nullptr;
  options.initial_state = InitialStateMode::kPrior;
  std::string why;
  options.sigmas.Parse("x=0.05,y=0.05,psi=0.3,u=0.01,v=0.01,r=0.2", &why);
  int iterations = 0;
  bool converged = false;
  for (auto _ : state) {
    std::vector<double> p = model->parameters();
    IdentificationSummary summary;
    converged = Identify(*model, trials, fit, options, &p, &summary);
    iterations = summary.iterations;
  }
  state.counters["iterations"] = iterations;
  state.counters["converged"] = converged ? 1 : 0;
}
BENCHMARK(BM_FitSeaTrials)->Unit(benchmark::kMillisecond);
#endif

#ifdef SHIPFIT_HAVE_identification
// The records of BM_FitHarbourRecords and the coefficients behind them.
struct HarbourCampaign {
  std::shared_ptr<const Model> start;        // the tank-test set
  std::vector<double> truth;                 // the parameters that made the records
  std::vector<std::string> free;
  std::vector<Trial> trials;
};

const std::vector<std::pair<const char*, double>>& HarbourTruthFactors() {
  static const std::vector<std::pair<const char*, double>> factors = {
      {"X0F", 1.10}, {"X0A", 0.90}, {"Xvr", 1.12}, {"Yv", 0.88}, {"Yr", 1.10}, {"Nv", 1.12}, {"Nr", 0.90},
      {"CD", 1.08}, {"CrY", 0.90}, {"CrN", 1.10}, {"tP", 0.90}, {"wP0", 1.12}, {"tR", 1.15}, {"aH", 0.88},
      {"xH", 0.90}, {"lR", 1.10}, {"epsilon", 0.92}, {"kx", 1.10}, {"gammaN", 0.90}, {"gammaP", 1.10}};
  return factors;
}

// One record: rudder orders held 8-40 s (uniform in +-35 deg, moved at the 20 deg/s servo rate), the
// revolutions changed every 60-120 s among ahead settings, with an astern phase in every other record,
// sampled at 10 Hz for 660 s; AR(1) noise (correlation 0.95) on x, y, psi, u, v, r.
Trajectory HarbourRecord(const Model& truth, int k) {
  std::mt19937_64 rng(1000 + static_cast<std::uint64_t>(k));
  std::uniform_real_distribution<double> uniform(0.0, 1.0);
  const double duration = 660.0, rate = 20.0;
  ManoeuvreSpec spec;
  spec.type = ManoeuvreType::kRudderTable;
  spec.text = "rudder:(harbour record " + std::to_string(k) + ")";
  double t = 0.0, delta = 0.0;
  spec.table_t = {0.0};
  spec.table_delta_deg = {0.0};
  while (t < duration) {
    t += 8.0 + 32.0 * uniform(rng);
    const double order = std::round(70.0 * uniform(rng) - 35.0);
    spec.table_t.push_back(t);
    spec.table_delta_deg.push_back(delta);
    t += std::abs(order - delta) / rate;
    spec.table_t.push_back(t);
    spec.table_delta_deg.push_back(order);
    delta = order;
  }
  InputChannel n;
  n.given = true;
  n.source = "n_rps of harbour record " + std::to_string(k);
  const double settings[] = {8.0, 6.0, 10.0, 7.0, 9.0, 5.0};
  double tn = 0.0, value = settings[k % 6];
  n.t = {0.0};
  n.values = {value};
  for (int change = 0; tn < duration; ++change) {
    tn += 60.0 + 60.0 * uniform(rng);
    const double next = (k % 2 == 1 && change == 2) ? -5.0 : settings[(k + change + 1) % 6];
    n.t.push_back(tn);
    n.values.push_back(value);
    tn += std::abs(next - value) / 2.0;  // 2 rps/s
    n.t.push_back(tn);
    n.values.push_back(next);
    value = next;
  }
  SimulationConfig config;
  config.integrator.type = IntegratorType::kDormandPrince;
  config.integrator.tolerance = 1e-8;
  config.duration = duration;
  config.sample = 0.1;
  config.extra_channels = true;  // the n_rps column the fit reads
  config.rudder_as_recorded = true;
  config.inputs.n = n;
  ModelState<double> x0 = ModelState<double>::Zero();
  x0[kU] = 0.3163326254 * settings[k % 6] / 8.0;
  config.initial_state = x0;
  Trajectory run;
  const SimulationStatus status = Simulate(truth, spec, config, &run);
  if (!status.ok()) throw std::runtime_error("harbour record " + std::to_string(k) + ": " + status.message);
  const double sigma[] = {0.05, 0.05, DegToRad(0.3), 0.005, 0.005, DegToRad(0.1)};
  std::vector<double>* channels[] = {&run[Channel::kX], &run[Channel::kY], &run[Channel::kPsi],
                                     &run[Channel::kU],  &run[Channel::kV], &run[Channel::kR]};
  std::normal_distribution<double> normal(0.0, 1.0);
  const double phi = 0.95;
  for (int c = 0; c < 6; ++c) {
    double e = sigma[c] * normal(rng);
    for (double& value : *channels[c]) {
      value += e;
      e = phi * e + std::sqrt(1.0 - phi * phi) * sigma[c] * normal(rng);
    }
  }
  return run;
}

HarbourCampaign MakeHarbourCampaign() {
  Database db = ReadDatabase(std::string(SHIPFIT_SOURCE_DIR) + "/coefficients/esso-osaka.xml");
  Ship& ship = db.FindShip("esso-osaka-3m");
  HarbourCampaign c;
  c.start = BuildModel(ship, ship.FindSet(""), ModelOptions());
  CoefficientSet truth_set = ship.FindSet("");
  for (const auto& [name, factor] : HarbourTruthFactors()) {
    Coefficient* coefficient = truth_set.Find(name);
    coefficient->quantity = Quantity::FromValue(coefficient->value() * factor);
    c.free.push_back(name);
  }
  const std::shared_ptr<const Model> truth = BuildModel(ship, truth_set, ModelOptions());
  c.truth = truth->parameters();
  for (int k = 0; k < 9; ++k) {
    c.trials.push_back(PrepareTrial("harbour-" + std::to_string(k + 1) + ".csv", HarbourRecord(*truth, k)));
  }
  return c;
}

void BM_FitHarbourRecords(benchmark::State& state) {
  const HarbourCampaign c = MakeHarbourCampaign();
  FitConfig fit;
  fit.free = c.free;
  IdentificationOptions options;
  options.verbose = std::getenv("SHIPFIT_BENCH_VERBOSE") != nullptr;
  options.shooting = ShootingType::kMultiple;
  options.segment_length = static_cast<double>(state.range(0));  // [s]
  options.initial_state = InitialStateMode::kPrior;
  options.threads = 2;
  std::string why;
  options.sigmas.Parse("x=0.05,y=0.05,psi=0.3,u=0.005,v=0.005,r=0.1", &why);
  std::size_t samples = 0;
  for (const Trial& t : c.trials) samples += t.data.size();
  int iterations = 0;
  bool converged = false;
  double worst = 0.0, worst_se = 0.0;
  for (auto _ : state) {
    std::vector<double> p = c.start->parameters();
    IdentificationSummary summary;
    converged = Identify(*c.start, c.trials, fit, options, &p, &summary);
    iterations = summary.iterations;
    worst = worst_se = 0.0;
    for (const CoefficientEstimate& e : summary.coefficients) {
      const std::size_t i = static_cast<std::size_t>(e.index);
      worst = std::max(worst, std::abs(p[i] - c.truth[i]) / std::abs(c.truth[i]));
      worst_se = std::max(worst_se, std::abs(p[i] - c.truth[i]) / e.std_error);
      if (options.verbose) {
        std::fprintf(stderr, "%-8s truth %12.6g start %12.6g fitted %12.6g  std_error %10.3g (classic %10.3g)  "
                     "error/se %6.2f\n", e.name.c_str(), c.truth[i], c.start->parameters()[i], p[i], e.std_error,
                     e.std_error_classic, (p[i] - c.truth[i]) / e.std_error);
      }
    }
  }
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["samples"] = static_cast<double>(samples);
  state.counters["iterations"] = iterations;
  state.counters["converged"] = converged ? 1 : 0;
  state.counters["worst_rel_error"] = worst;
  state.counters["worst_error_per_se"] = worst_se;
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_FitHarbourRecords)->Arg(5)->Arg(2)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
#endif

#ifdef SHIPFIT_HAVE_analysis
void BM_Uncertainty10kTurns(benchmark::State& state) {
  const AbkowitzModel model = LoadMariner();
  const ManoeuvreSpec turn = ManoeuvreSpec::Parse("turn:35");
  const CoefficientDistribution distribution = RelativeSigmaDistribution(model, 0.05, {});
  UncertaintyOptions options;
  options.samples = 10000;
  options.seed = 1;
  options.threads = 2;
  options.simulation.integrator.type = IntegratorType::kDormandPrince;
  options.simulation.integrator.tolerance = 1e-6;
  options.simulation.duration = 0.0;  // until complete (540 deg)
  UncertaintySummary summary;
  for (auto _ : state) {
    PropagateUncertainty(model, turn, distribution, options, &summary);
    benchmark::DoNotOptimize(summary.metrics.data());
  }
  state.counters["samples"] = summary.samples;
  state.counters["failed"] = summary.failed;
  state.counters["metrics"] = static_cast<double>(summary.metrics.size());
}
BENCHMARK(BM_Uncertainty10kTurns)->Unit(benchmark::kMillisecond)->UseRealTime();
#endif

}  // namespace
}  // namespace shipfit

BENCHMARK_MAIN();
