// Cost per time step of the hydrodynamic loads (Google Benchmark), for scripts/bench:
// first-order excitation, Newman's approximation and the full difference-frequency QTF with
// 100 wave components, for 1 and 2 bodies; a heading refresh (Newman, full QTF); and the
// radiation convolution (60 s of memory at dt = 0.1 s). Uses the IEA-15 VolturnUS-S data set (first
// order and .12d) when
// ../shared/data is present; the two-body cases stack that body twice.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/environment/wave_components.hpp"
#include "engine/hydro/hydro_component.hpp"
#include "engine/hydro/radiation_memory.hpp"
#include "engine/hydro/wave_loads.hpp"
#include "io/wamit_reader.hpp"

namespace fh = floatsweep::engine::hydro;
namespace fm = floatsweep::model;

namespace {

const std::string kRoot =
    FLOATSWEEP_SHARED_DATA_DIR "/hydro/iea15_umaine_volturnus_semi/IEA-15-240-RWT-UMaineSemi";

const fh::HydroDatabase& database() {
  static const auto db =
      std::make_unique<fh::HydroDatabase>(floatsweep::io::read_wamit(kRoot, 1.0, 1025.0, 9.80665));
  return *db;
}

std::vector<floatsweep::engine::environment::WaveComponent> storm(const fh::HydroDatabase& db) {
  fm::Waves w;
  w.spectrum = fm::WaveSpectrum::jonswap;
  w.hs_m = 8.0;
  w.tp_s = 12.0;
  w.gamma = 2.5;
  w.components = 100;
  w.seed = 3;
  // Inside the QTF's own frequency range, which is narrower than the first-order data.
  w.omega_min_rad_s = std::max(0.3, db.difference_qtf->omega_rad_s.front());
  w.omega_max_rad_s = std::min(1.5, db.difference_qtf->omega_rad_s.back());
  return floatsweep::engine::environment::discretise(w, 200.0, 9.80665);
}

void wave_loads(benchmark::State& state, fm::WaveDrift drift) {
  if (!std::filesystem::exists(kRoot + ".1")) {
    state.SkipWithError("shared data not found");
    return;
  }
  const auto& db = database();
  const int bodies = static_cast<int>(state.range(0));
  const double heading = db.difference_qtf->headings_deg.front();
  std::vector<int> set_bodies(static_cast<std::size_t>(bodies), 0);
  std::vector<Eigen::Vector2d> origins(static_cast<std::size_t>(bodies), Eigen::Vector2d::Zero());
  const fh::WaveLoads loads(db, set_bodies, origins, storm(db), heading, drift, {});
  Eigen::VectorXd f1, f2;
  double t = 0.0;
  for (auto _ : state) {
    loads.evaluate(t, f1, f2);
    benchmark::DoNotOptimize(f2.data());
    t += 0.1;
  }
  state.counters["qtf_grid"] = loads.qtf_grid_size();
}

// A heading refresh (update_heading with the yaw alternating by 2 deg, within the one QTF
// heading's tolerance): first-order re-interpolation plus, for the full QTF, the blend of two
// precomputed blocks per mode; the cost of a step that follows a yaw change of 0.5 deg or more.
void heading_refresh(benchmark::State& state, fm::WaveDrift drift) {
  if (!std::filesystem::exists(kRoot + ".1")) {
    state.SkipWithError("shared data not found");
    return;
  }
  const auto& db = database();
  fh::WaveLoads loads(db, {0}, {Eigen::Vector2d::Zero()}, storm(db),
                      db.difference_qtf->headings_deg.front(), drift, {});
  double yaw = 0.0175;  // rad, about 1 deg
  for (auto _ : state) {
    loads.update_heading(0, yaw);
    benchmark::DoNotOptimize(loads.mean().data());
    yaw = -yaw;
  }
}

void radiation(benchmark::State& state) {
  const int n = 6 * static_cast<int>(state.range(0));
  fh::RetardationFunctions k;
  k.dt_s = 0.1;
  k.k.assign(601, Eigen::MatrixXd::Random(n, n));
  fh::RadiationMemory memory(k);
  memory.start(Eigen::VectorXd::Zero(n));
  const Eigen::VectorXd nu = Eigen::VectorXd::Random(n);
  for (auto _ : state) {
    memory.begin_step(k.dt_s, 0.5);
    benchmark::DoNotOptimize(memory.force(nu).data());
    memory.end_step(nu);
  }
}

}  // namespace

BENCHMARK_CAPTURE(wave_loads, first_order, fm::WaveDrift::none)->Arg(1)->Arg(2);
BENCHMARK_CAPTURE(wave_loads, newman, fm::WaveDrift::newman)->Arg(1)->Arg(2);
BENCHMARK_CAPTURE(wave_loads, full_qtf, fm::WaveDrift::full_qtf)->Arg(1)->Arg(2);
BENCHMARK_CAPTURE(heading_refresh, newman, fm::WaveDrift::newman);
BENCHMARK_CAPTURE(heading_refresh, full_qtf, fm::WaveDrift::full_qtf);
BENCHMARK(radiation)->Arg(1)->Arg(2);
BENCHMARK_MAIN();
