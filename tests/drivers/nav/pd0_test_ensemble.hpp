#pragma once

// Test-only: the ensemble the PD0, DVL and benchmark code starts from (a
// WorkHorse-style 4-beam, 25 deg DVL in instrument coordinates, bottom
// track with one range needing its MSB byte) and its bytes through
// encodePd0. The layout itself is checked against dolfyn (tests/interop).

#include <cstdint>
#include <vector>

#include "drivers/nav/pd0.hpp"
#include "drivers/nav/pd0_encoder.hpp"

namespace uvms::drivers::testing {

inline Pd0Ensemble testEnsemble() {
  Pd0Ensemble e;
  e.has_fixed = e.has_variable = e.has_bottom = true;
  e.fixed.firmware_version = 51;
  e.fixed.firmware_revision = 40;
  e.fixed.system_configuration = 0x43CB;  // beam-angle bits 11: "other", byte 58 holds it
  e.fixed.beams = 4;
  e.fixed.cells = 2;
  e.fixed.coordinate_transform = 0x0F;  // EX 01111: instrument, tilts, 3-beam, bin map
  e.fixed.beam_angle_deg = 25.0;
  e.variable.ensemble_number = 42;
  e.variable.rtc = {26, 12, 17, 9, 30, 15, 25};
  e.variable.sound_speed = 1500.0;
  e.variable.depth = 12.3;
  e.variable.heading_deg = 274.07;
  e.variable.pitch_deg = -1.23;
  e.variable.roll_deg = 4.56;
  e.variable.temperature_c = 12.34;
  e.variable.has_pressure = true;
  e.variable.pressure_pa = 123450.0;
  e.bottom.range = {12.34, 12.40, 12.50, 700.0};
  e.bottom.velocity = {0.512, -0.256, 0.010, -0.003};
  e.bottom.valid = {true, true, true, true};
  e.bottom.correlation = {200, 200, 200, 200};
  e.bottom.amplitude = {100, 100, 100, 100};
  e.bottom.percent_good = {99, 99, 99, 99};
  return e;
}

/// The ensemble's bytes, optionally with a velocity profile decoders skip.
inline std::vector<std::uint8_t> encoded(const Pd0Ensemble& e, bool velocity_profile = false) {
  std::vector<std::uint8_t> bytes(pd0EncodedSize(e, velocity_profile));
  bytes.resize(encodePd0(e, velocity_profile, bytes.data(), bytes.size()));
  return bytes;
}

}  // namespace uvms::drivers::testing
