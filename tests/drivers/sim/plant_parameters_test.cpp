#include "drivers/sim/plant_parameters.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "libuvms/config/config_node.hpp"
#include "tests/drivers/sim/sim_test_support.hpp"

namespace uvms::drivers::sim {
namespace {

using testing::configPath;
using testing::model;

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

void replace(std::string& text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  ASSERT_NE(at, std::string::npos) << from;
  text.replace(at, from.size(), to);
}

// Loads the default plant with one line edited (in a temporary copy whose
// relative paths are made absolute) and checks that the error names the
// copy, the edited line and the key.
void expectError(const std::string& from, const std::string& to, const std::string& key,
                 const std::string& what) {
  SCOPED_TRACE(to);
  std::string text = readFile(configPath("girona1000_plant.yaml"));
  replace(text, "layout: ../girona1000_thrusters.yaml",
          "layout: " + std::string(UVMS_SOURCE_DIR) + "/apps/config/girona1000_thrusters.yaml");
  replace(text, "config: girona1000_camera.yaml",
          "config: " + configPath("girona1000_camera.yaml"));
  replace(text, from, to);
  const auto line = 1 + std::count(text.begin(), text.begin() + text.find(to), '\n');
  const std::string path = ::testing::TempDir() + "plant_parameters_test.yaml";
  std::ofstream(path) << text;
  try {
    loadPlantParameters(path, model());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path + ":" + std::to_string(line) + ":"), std::string::npos) << message;
    EXPECT_NE(message.find(key), std::string::npos) << message;
    EXPECT_NE(message.find(what), std::string::npos) << message;
  }
  std::remove(path.c_str());
}

TEST(PlantParameters, DefaultFileLoads) {
  const PlantParameters& p = testing::defaultPlant();
  EXPECT_DOUBLE_EQ(p.physics_step, 0.001);
  EXPECT_EQ(p.thrusters.thrusters.size(), 6u);
  EXPECT_EQ(p.thruster_mismatch.forward_gain.size(), 6);
  EXPECT_EQ(p.thruster_mismatch.reverse_gain.size(), 6);
  EXPECT_EQ(p.buoyancy.trim_configuration.size(), model().nq);
  // Slightly positive: below 1 % of the weight of a ~200 kg vehicle.
  EXPECT_GT(p.buoyancy.net_buoyancy, 0.0);
  EXPECT_LT(p.buoyancy.net_buoyancy, 0.01 * 200.0 * kGravity);
  // The ECA is the slow arm, the Bravo the fast one.
  EXPECT_GT(p.eca.time_constant, p.bravo.time_constant);
  EXPECT_EQ(p.camera.width, 800);
  EXPECT_DOUBLE_EQ(p.camera_rate, 10.0);
  EXPECT_DOUBLE_EQ(p.camera_frame_timeout, 1.0);
}

// The true camera sits near the URDF's camera frame (a chain of fixed joints
// from base_link), which the calibration copies, but not on it: millimetres
// and tenths of a degree away, as a reseated housing is.
TEST(PlantParameters, TrueCameraSitsNearTheUrdfsCameraFrameButNotOnIt) {
  const PlantParameters& p = testing::defaultPlant();
  Eigen::Isometry3d placement = Eigen::Isometry3d::Identity();
  for (int f = model().roleFrame("camera"); f > 0; f = model().frames[f].parent) {
    placement = model().joints[model().frames[f].joint].placement * placement;
  }
  const double offset = (p.camera.body_T_camera.translation() - placement.translation()).norm();
  const double angle =
      Eigen::AngleAxisd(placement.linear().transpose() * p.camera.body_T_camera.linear()).angle();
  EXPECT_GT(offset, 1e-3);
  EXPECT_LT(offset, 0.02);
  EXPECT_GT(angle, 1e-3);
  EXPECT_LT(angle, 0.01);
}

// The default plant is not the controller's mirror: its thrusters, mass,
// damping and F/T sensor each differ from the figures the controller uses.
TEST(PlantParameters, DefaultPlantDiffersFromTheControllersModel) {
  const PlantParameters& p = testing::defaultPlant();
  EXPECT_GT((p.thruster_mismatch.forward_gain.array() - 1.0).abs().minCoeff(), 0.02);
  EXPECT_GT((p.thruster_mismatch.reverse_gain.array() - 1.0).abs().minCoeff(), 0.02);
  EXPECT_GT(p.thruster_mismatch.dead_band_scale, 1.0);
  EXPECT_NE(p.buoyancy.mass_scale, 1.0);
  EXPECT_NE(p.ft_scale, 1.0);
}

TEST(PlantParameters, BadFilesNameFileLineAndKey) {
  expectError("step: 0.001", "step: 0.5", "integration.step", "range");
  expectError("  net_buoyancy: 5.0", "  net_bouyancy: 5.0", "vehicle",
              "unknown key 'net_bouyancy'");
  expectError("    eca_joint3: 2.5", "    eca_joint3: 9.0", "eca_joint3", "range");
  expectError("  added_mass: [60.0, 130.0, 170.0, 10.0, 25.0, 20.0]",
              "  added_mass: [60.0, 130.0, 170.0, 10.0, 25.0]", "vehicle.added_mass", "6");
  expectError("  gain: [0.91, 0.88, 0.93, 0.90, 0.87, 0.92]",
              "  gain: [0.91, 0.88, 0.0, 0.90, 0.87, 0.92]", "thrusters.gain", "entry 2");
  expectError("  reverse_gain: [0.86, 0.89, 0.84, 0.88, 0.90, 0.85]",
              "  reverse_gain: [0.86, 0.89, 0.84, 0.88, 0.90]", "thrusters.reverse_gain", "6");
  expectError("  mass_scale: 1.05", "  mass_scale: 5.0", "vehicle.mass_scale", "range");
  expectError("  scale: 1.02", "  scale: -1.0", "ft_sensor.scale", "range");
  expectError("    position: [0.004, -0.003, 0.005]", "    position: [0.4, -0.003, 0.005]",
              "camera.error.position", "0.1 m");
  // Below two frame periods (0.2 s at 10 Hz).
  expectError("  frame_timeout: 1.0", "  frame_timeout: 0.15", "camera.frame_timeout", "range");
  expectError("    focal_scale: 1.0045", "    focal_scale: .nan", "camera.error.focal_scale",
              "finite");
  expectError("  bravo: {time_constant: 0.05, feedback_rate: 50.0, timeout: 0.1}",
              "  bravo: {time_constant: 0.05, feedback_rate: 50.0, timeout: 0.01}",
              "arms.bravo.timeout", "feedback period");
  expectError("  time_constant: 0.1\n", "  time_constant: fast\n", "thrusters.time_constant",
              "number");
  expectError("  net_buoyancy: 5.0", "  net_buoyancy: -3000.0", "vehicle", "negative buoyancy");
}

TEST(PlantParameters, ReferencedFilesMustExist) {
  std::string text = readFile(configPath("girona1000_plant.yaml"));
  replace(text, "layout: ../girona1000_thrusters.yaml", "layout: nowhere.yaml");
  const std::string path = ::testing::TempDir() + "plant_parameters_missing.yaml";
  std::ofstream(path) << text;
  try {
    loadPlantParameters(path, model());
    ADD_FAILURE() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("thrusters.layout: cannot open"), std::string::npos)
        << e.what();
  }
  std::remove(path.c_str());
  EXPECT_THROW(loadPlantParameters("/nonexistent/plant.yaml", model()), ConfigError);
}

}  // namespace
}  // namespace uvms::drivers::sim
