// Per-tick cost of the contact-force chain on the Girona1000: FT processing,
// adaptive admittance, reaction feed-forward, and the three wired together
// on the model's frames (what the control tick runs while probing).

#include <array>
#include <random>

#include <benchmark/benchmark.h>

#include "libuvms/force/contact_force_controller.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/model/model.hpp"

namespace {

const uvms::Model& girona1000() {
  static const uvms::Model model =
      uvms::buildModel(UVMS_SOURCE_DIR "/apps/config/girona1000.urdf",
                       UVMS_SOURCE_DIR "/apps/config/girona1000_model.yaml");
  return model;
}

const uvms::ForceConfig& config() {
  static const uvms::ForceConfig c =
      uvms::ForceConfig::loadFile(UVMS_SOURCE_DIR "/apps/config/force.yaml");
  return c;
}

// A probing configuration and a stream of readings (about 15 N of contact
// plus 0.25 N of noise), precomputed so the loop times only the tick.
struct Fixture {
  Fixture() : data(girona1000()) {
    const uvms::Model& model = girona1000();
    const Eigen::VectorXd q = Eigen::VectorXd::Constant(model.nq, 0.3);
    uvms::forwardKinematics(model, data,
                            uvms::vehiclePose({1, 2, 10}, Eigen::Quaterniond::Identity()), q);
    sensor = data.oMf[model.roleFrame("ft_sensor")];
    tip = data.oMf[model.roleFrame("probe_tip")];
    desired = tip;
    desired.translation() += 0.05 * tip.linear().col(2);
    std::mt19937 rng(1);
    std::normal_distribution<double> noise(0.0, 0.25);
    for (auto& r : readings) {
      r << noise(rng), noise(rng), -15.0 + noise(rng), 0.5, -0.3, 0.01;
    }
  }
  uvms::Data data;
  Eigen::Isometry3d sensor, tip, desired;
  std::array<uvms::Wrench, 256> readings;
};

void BM_FtProcessing(benchmark::State& state) {
  Fixture f;
  uvms::FtProcessor ft(config().ft_processing);
  std::size_t i = 0;
  for (auto _ : state) {
    if (ft.update(f.readings[i++ & 255], f.sensor, f.tip, 0.01).status ==
        uvms::FtStatus::kNonFinite) {
      state.SkipWithError("non-finite FT sample");
      break;
    }
  }
}
BENCHMARK(BM_FtProcessing);

void BM_AdaptiveAdmittance(benchmark::State& state) {
  Fixture f;
  uvms::AdaptiveAdmittance admittance(config().admittance);
  uvms::Wrench h;
  h << 0.1, -0.2, 15.0, 0.0, 0.0, 0.0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(admittance.update(f.desired, f.tip, h, 0.01));
  }
}
BENCHMARK(BM_AdaptiveAdmittance);

void BM_ReactionFeedforward(benchmark::State& state) {
  Fixture f;
  const Eigen::Vector3d force(3.0, -1.0, 15.0);
  for (auto _ : state) {
    benchmark::DoNotOptimize(
        uvms::reactionFeedforward(force, f.tip.translation(), f.data.oMf[0], 1.0));
  }
}
BENCHMARK(BM_ReactionFeedforward);

void BM_ContactForceTick(benchmark::State& state) {
  Fixture f;
  uvms::ContactForceController controller(girona1000(), config());
  std::size_t i = 0;
  for (auto _ : state) {
    if (controller.update(f.data, f.readings[i++ & 255], f.desired, 0.01).contact.status ==
        uvms::FtStatus::kNonFinite) {
      state.SkipWithError("non-finite FT sample");
      break;
    }
  }
}
BENCHMARK(BM_ContactForceTick);

}  // namespace

BENCHMARK_MAIN();
