#include "drivers/nav/dvl_driver.hpp"

#include <cmath>

#include "drivers/nav/stream_loops.hpp"

namespace uvms::drivers {

void DvlDriver::poll(AidingQueue& out) noexcept {
  drainTransport(transport_, clock_,
                 [&](const std::uint8_t* data, std::size_t size, double now) noexcept {
                   consume(data, size, now, out);
                 });
}

void DvlDriver::consume(const std::uint8_t* data, std::size_t size, double now,
                        AidingQueue& out) noexcept {
  const double stamp = now - config_.link.latency;
  if (config_.link.format == NavFormat::kPd6) {
    forEachRecord<Pd6Record>(pd6_, data, size,
                             [&](const Pd6Record& r) noexcept { handle(r, stamp, out); });
    return;
  }
  std::size_t offset = 0;
  do {
    offset += pd0_.feed(data + offset, size - offset);
    while (pd0_.next(ensemble_))
      handle(ensemble_, stamp, out);
  } while (offset < size);
}

void DvlDriver::handle(const Pd0Ensemble& e, double stamp, AidingQueue& out) noexcept {
  if (!e.has_bottom) {
    ++stats_.no_bottom_track;
    return;
  }
  if (e.has_fixed && std::abs(e.fixed.beam_angle_deg - config_.beam_angle_deg) > 0.5) {
    ++stats_.beam_angle_mismatch;
  }
  const Pd0Coordinates frame = e.has_fixed ? e.fixed.coordinates() : Pd0Coordinates::kInstrument;
  if (frame != Pd0Coordinates::kInstrument && frame != Pd0Coordinates::kShip) {
    ++stats_.unsupported_coordinates;
    return;
  }
  navigation::DvlSample s;
  s.stamp = stamp;
  const Pd0BottomTrack& b = e.bottom;
  s.bottom_lock = b.valid[0] && b.valid[1] && b.valid[2];
  if (s.bottom_lock)
    s.velocity = {b.velocity[0], b.velocity[1], b.velocity[2]};
  // Mean vertical range of the beams that found the bottom.
  double sum = 0.0;
  int found = 0;
  for (double r : b.range) {
    if (r > 0.0) {
      sum += r;
      ++found;
    }
  }
  s.altitude = found > 0 ? sum / found : 0.0;
  if (found == 0)
    s.bottom_lock = false;
  if (out.push(s))
    ++stats_.samples;
}

void DvlDriver::handle(const Pd6Record& r, double stamp, AidingQueue& out) noexcept {
  if (r.kind == Pd6Kind::kBd) {
    pd6_altitude_ = r.range;
    return;
  }
  if (r.kind != Pd6Kind::kBi)
    return;
  navigation::DvlSample s;
  s.stamp = stamp;
  s.bottom_lock = r.good;
  if (r.good)
    s.velocity = {r.velocity[0], r.velocity[1], r.velocity[2]};
  s.altitude = pd6_altitude_;
  if (out.push(s))
    ++stats_.samples;
}

}  // namespace uvms::drivers
