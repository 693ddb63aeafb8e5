"""A PD0 recording generator for the interop tests, written from the field
layout of Teledyne's PD0 format (as documented in drivers/nav/pd0.hpp and
read by dolfyn/io/rdi.py) with Python's struct module, independently of our
C++ decoder: header, fixed leader (59 bytes, firmware 51.40 = WorkHorse),
variable leader (65 bytes), a water-profile velocity type (skipped by our
decoder, read by dolfyn) and bottom track (85 bytes), then the checksum."""
import struct

SYSTEM_CONFIGURATION = 0x41CB  # 600 kHz, convex, down; beam-angle bits 01 (dolfyn refuses 11)


def ensemble(number, heading, pitch, roll, velocity_mm_s, range_cm, coordinate_transform=0x0F,
             beam_angle=25, cells=2, rtc=(26, 12, 17, 9, 30, 15, 25), pressure_dapa=12345,
             temperature=1234, depth_dm=123, sound_speed=1500):
    """One ensemble's bytes. Angles in 0.01 deg, velocities in mm/s
    (-32768 = bad), ranges in cm (up to 24 bits), pressure in daPa."""
    fixed = bytearray(59)
    struct.pack_into("<HBBH", fixed, 0, 0x0000, 51, 40, SYSTEM_CONFIGURATION)
    fixed[8] = 4
    fixed[9] = cells
    struct.pack_into("<HHH", fixed, 10, 1, 100, 50)  # pings, cell size [cm], blank [cm]
    fixed[25] = coordinate_transform
    struct.pack_into("<H", fixed, 32, 120)  # bin 1 distance [cm]
    fixed[58] = beam_angle
    variable = bytearray(65)
    struct.pack_into("<HH", variable, 0, 0x0080, number & 0xFFFF)
    variable[4:11] = bytes(rtc)
    variable[11] = number >> 16
    struct.pack_into("<HHHhh", variable, 14, sound_speed, depth_dm, heading, pitch, roll)
    struct.pack_into("<h", variable, 26, temperature)
    struct.pack_into("<I", variable, 48, pressure_dapa)
    variable[57] = 20  # Y2K century
    variable[58:65] = bytes(rtc)
    profile = bytearray(2 + 8 * cells)
    struct.pack_into("<H", profile, 0, 0x0100)
    bottom = bytearray(85)
    struct.pack_into("<H", bottom, 0, 0x0600)
    for i in range(4):
        struct.pack_into("<H", bottom, 16 + 2 * i, range_cm[i] & 0xFFFF)
        struct.pack_into("<h", bottom, 24 + 2 * i, velocity_mm_s[i])
        bottom[32 + i] = 200 - i
        bottom[36 + i] = 100
        bottom[40 + i] = 99 - i
        bottom[77 + i] = range_cm[i] >> 16
    parts = [fixed, variable, profile, bottom]
    offsets = []
    at = 6 + 2 * len(parts)
    for part in parts:
        offsets.append(at)
        at += len(part)
    body = bytearray(b"\x7f\x7f") + struct.pack("<HBB", at, 0, len(parts))
    body += struct.pack("<%dH" % len(parts), *offsets)
    for part in parts:
        body += part
    body += struct.pack("<H", sum(body) & 0xFFFF)
    return bytes(body)
