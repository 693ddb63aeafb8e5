#pragma once

// Teledyne RDI PD0 ensembles written from a Pd0Ensemble, in the layout
// pd0.hpp documents and decodePd0 reads: the header, the data types the
// ensemble has (fixed leader 59 bytes, firmware 51.x layout; variable
// leader 65 bytes with the Y2K clock; bottom track 85 bytes), optionally a
// water-profile velocity type (0x0100, cells x beams) with every cell marked
// bad, for readers that expect a profile (dolfyn's does; ours skips it), and
// the checksum. Recordings of the simulator (nav_sample_recorder.hpp) and
// the decoder's tests use it; dolfyn's RDI reader reads what it writes
// (tests/interop).

#include <cstddef>
#include <cstdint>

#include "drivers/nav/pd0.hpp"

namespace uvms::drivers {

/// Bytes encodePd0 writes for `ensemble`, checksum included.
std::size_t pd0EncodedSize(const Pd0Ensemble& ensemble, bool velocity_profile) noexcept;

/// Writes the ensemble into `out` and returns its size, or 0 if it does not
/// fit in `capacity`. Numbers are rounded to the format's units (0.01 deg,
/// dm, cm, mm/s, daPa) and saturated to its fields; an invalid bottom-track
/// velocity is written as the -32768 marker.
std::size_t encodePd0(const Pd0Ensemble& ensemble, bool velocity_profile, std::uint8_t* out,
                      std::size_t capacity) noexcept;

}  // namespace uvms::drivers
