#include "apps/uvms_nav/estimate_output.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "apps/common/json_writer.hpp"
#include "libuvms/navigation/sensor_mount.hpp"

namespace uvms::apps {

namespace {

constexpr const char* kCsvHeader =
    "stamp,north,east,down,roll,pitch,yaw,v_north,v_east,v_down,sd_north,sd_east,sd_down,"
    "sd_heading,valid,missing";

std::vector<std::string> missing(const navigation::NavigationStatus& status) {
  std::vector<std::string> names;
  for (int i = 0; i < navigation::kAidingCount; ++i) {
    if (status.missing[i])
      names.emplace_back(navigation::aidingName(static_cast<navigation::Aiding>(i)));
  }
  return names;
}

}  // namespace

void EstimateOutput::header() {
  if (format_ == EstimateFormat::kCsv)
    out_ << kCsvHeader << '\n';
}

void EstimateOutput::write(const navigation::NavigationEstimate& e) {
  const navigation::NavigationState& s = e.state;
  const Eigen::Vector3d rpy = navigation::rpyFromRotation(s.orientation.toRotationMatrix());
  const Eigen::Vector3d position_sd = e.covariance.diagonal().head<3>().cwiseSqrt();
  // The error state's attitude is a rotation in NED: its down part is the
  // heading error.
  const double heading_sd = std::sqrt(e.covariance(8, 8));
  const std::vector<std::string> absent = missing(e.status);
  if (format_ == EstimateFormat::kJsonl) {
    JsonWriter json(out_);
    json.beginObject();
    json.key("stamp").value(e.stamp);
    json.key("position").value(s.position);
    json.key("rpy").value(rpy);
    json.key("velocity").value(s.velocity);
    json.key("position_sd").value(position_sd);
    json.key("heading_sd").value(heading_sd);
    json.key("valid").value(e.status.valid);
    json.key("missing").value(absent);
    json.endObject();
    out_ << '\n';
    return;
  }
  char row[512];
  int n = std::snprintf(row, sizeof row, "%.17g", e.stamp);
  for (const Eigen::Vector3d* v : {&s.position, &rpy, &s.velocity, &position_sd}) {
    n += std::snprintf(row + n, sizeof row - n, ",%.17g,%.17g,%.17g", v->x(), v->y(), v->z());
  }
  std::snprintf(row + n, sizeof row - n, ",%.17g,%d,", heading_sd, e.status.valid ? 1 : 0);
  out_ << row;
  for (std::size_t i = 0; i < absent.size(); ++i)
    out_ << (i == 0 ? "" : "|") << absent[i];
  out_ << '\n';
}

}  // namespace uvms::apps
