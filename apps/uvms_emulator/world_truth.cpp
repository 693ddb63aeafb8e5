#include "apps/uvms_emulator/world_truth.hpp"

#include <ostream>

#include "apps/common/json_writer.hpp"

namespace uvms::apps {

void writeWorldTruth(const drivers::sim::Simulator& sim, std::ostream& out) {
  using drivers::sim::MagnetEventType;
  const drivers::sim::Plant& plant = sim.plant();
  JsonWriter json(out);
  json.beginObject();
  json.key("time").value(sim.clock().now());
  json.key("depth").value(plant.state().position.z());
  const Eigen::Vector3d velocity = plant.state().orientation * plant.state().twist.head<3>().eval();
  json.key("velocity").value(velocity);
  json.key("magnet_attached").value(plant.magnet().attached());
  json.key("piston").value(plant.pistonExtension());
  json.key("arm_fold_error").value(plant.armFoldError());
  int detachments = 0;
  json.key("magnet_events").beginArray();
  for (const drivers::sim::MagnetEvent& event : sim.magnetEvents()) {
    json.beginObject();
    json.key("time").value(event.time);
    json.key("type").value(drivers::sim::toString(event.type));
    json.key("tension").value(event.tension);
    json.key("moment").value(event.moment);
    json.endObject();
    if (event.type == MagnetEventType::kDetachedByForce ||
        event.type == MagnetEventType::kDetachedByMoment) {
      ++detachments;
    }
  }
  json.endArray();
  json.key("detachments").value(detachments);
  json.endObject();
  out << '\n';
}

}  // namespace uvms::apps
