// uvms_kin: pose and geometric Jacobian of one frame of the UVMS, as JSON.
//
// The seam through which anyone can cross-check our kinematics against
// another library (tests/interop does so against Pinocchio). The interface
// is fixed; see README.md.

#include <iostream>

#include <Eigen/Geometry>

#include "apps/common/app_main.hpp"
#include "apps/common/cli.hpp"
#include "apps/common/configuration_args.hpp"
#include "apps/common/json_writer.hpp"
#include "libuvms/config/config_node.hpp"
#include "libuvms/kinematics/forward_kinematics.hpp"
#include "libuvms/kinematics/jacobian.hpp"
#include "libuvms/model/data.hpp"
#include "libuvms/model/model.hpp"

namespace {

constexpr const char* kUsage =
    "usage: uvms_kin [--urdf FILE] [--config FILE] --frame NAME --pose X Y Z QW QX QY QZ\n"
    "                --q Q1 ... QN [--piston P]\n"
    "       uvms_kin [--urdf FILE] [--config FILE] --list-frames\n"
    "\n"
    "Prints {\"frame\", \"position\", \"quaternion\" [w,x,y,z], \"columns\", \"jacobian\"}:\n"
    "the frame's pose in NED and its 6 x nv geometric Jacobian (rows: linear x,y,z then\n"
    "angular x,y,z in NED; columns in zeta order: vehicle body twist, ECA joints, Bravo\n"
    "joints). --pose is the vehicle body frame in NED (unit quaternion, body to NED);\n"
    "--q are the arm joints in zeta order; --piston the auxiliary joint(s), default 0.\n"
    "Exit status 2 on a usage error (unknown frame, wrong number of joints, ...).\n";

int run(int argc, char** argv) {
  using uvms::apps::UsageError;
  const uvms::apps::CommandLine cli(argc, argv,
                                    {{"--urdf", 1},
                                     {"--config", 1},
                                     {"--frame", 1},
                                     {"--pose", 7},
                                     {"--q", -1},
                                     {"--piston", -1},
                                     {"--list-frames", 0},
                                     {"--help", 0}});
  if (cli.has("--help")) {
    std::cout << kUsage;
    return 0;
  }
  if (!cli.positional().empty()) {
    throw UsageError("unexpected argument '" + cli.positional().front() + "'");
  }
  const uvms::Model model = uvms::apps::loadModel(cli, "--config");

  if (cli.has("--list-frames")) {
    for (const auto& frame : model.frames) {
      std::cout << frame.name << '\n';
    }
    return 0;
  }

  const std::string frame_name = cli.value("--frame", "");
  if (frame_name.empty()) {
    throw UsageError("--frame is required");
  }
  const int frame = model.findFrame(frame_name);
  if (frame < 0) {
    throw UsageError("unknown frame '" + frame_name + "' (see --list-frames)");
  }
  const uvms::apps::Configuration configuration = uvms::apps::parseConfiguration(cli, model);

  uvms::Data data(model);
  uvms::forwardKinematics(model, data, configuration.vehicle_pose, configuration.q);
  uvms::Jacobian J(6, model.nv);
  uvms::frameJacobian(model, data, frame, J);

  const Eigen::Isometry3d& placement = data.oMf[frame];
  const Eigen::Quaterniond rotation(placement.linear());
  uvms::apps::JsonWriter json(std::cout);
  json.beginObject();
  json.key("frame").value(frame_name);
  json.key("position").value(Eigen::VectorXd(placement.translation()));
  json.key("quaternion")
      .value(
          Eigen::VectorXd(Eigen::Vector4d(rotation.w(), rotation.x(), rotation.y(), rotation.z())));
  json.key("columns").value(model.velocity_names);
  json.key("jacobian").rows(J);
  json.endObject();
  std::cout << '\n';
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  return uvms::apps::runApp({"uvms_kin", kUsage, 2}, run, argc, argv);
}
