#include "drivers/nav/nav_sensor_suite.hpp"

namespace uvms::drivers {

namespace {

constexpr std::array<const char*, kNmeaRejectCount> kNmeaRejects{
    "no_checksum", "bad_checksum", "too_long", "too_many_fields", "garbage"};
constexpr std::array<const char*, kPd0RejectCount> kPd0Rejects{
    "bad_length", "bad_checksum", "bad_offsets", "truncated_type", "garbage_bytes"};
constexpr std::array<const char*, kPd6RejectCount> kPd6Rejects{"malformed", "too_long", "garbage"};

void addFramer(const NmeaFramer& framer, NavCounters& out) noexcept {
  out.add("sentences", framer.sentences());
  for (int i = 0; i < kNmeaRejectCount; ++i)
    out.add(kNmeaRejects[i], framer.rejects()[i]);
}

void addNmea(const NmeaNavDriver& driver, NavCounters& out) noexcept {
  const NmeaDriverStats& s = driver.stats();
  out.add("samples", s.samples);
  out.add("malformed", s.malformed);
  out.add("no_fix", s.no_fix);
  out.add("ignored", s.ignored);
  addFramer(driver.framer(), out);
}

}  // namespace

NavSensorSuite::NavSensorSuite(const NavSensorsConfig& config, const Clock& clock,
                               TransportOpener open)
    : config_(config), open_(std::move(open)) {
  const auto link = [this](NavStream s) -> Link& { return links_[static_cast<int>(s)]; };
  if (config_.imu)
    imu_.emplace(link(NavStream::kImu), clock, *config_.imu);
  if (config_.dvl)
    dvl_.emplace(link(NavStream::kDvl), clock, *config_.dvl);
  const std::array<const std::optional<NmeaDriverConfig>*, 3> nmea{&config_.ahrs, &config_.gps,
                                                                   &config_.depth};
  for (std::size_t i = 0; i < nmea_.size(); ++i) {
    if (*nmea[i])
      nmea_[i].emplace(links_[kFirstNmea + i], clock, **nmea[i]);
  }
}

void NavSensorSuite::start(double) {
  try {
    for (int i = 0; i < kNavStreamCount; ++i) {
      if (const NavSensorConfig* c = config_.link(static_cast<NavStream>(i)))
        links_[i].opened = open_(c->transport);
    }
  } catch (...) {
    stop();
    throw;
  }
}

void NavSensorSuite::poll(double, ImuQueue& imu, AidingQueue& aiding) noexcept {
  if (imu_)
    imu_->poll(imu, aiding);
  if (dvl_)
    dvl_->poll(aiding);
  for (auto& driver : nmea_) {
    if (driver)
      driver->poll(aiding);
  }
}

void NavSensorSuite::stop() noexcept {
  for (Link& link : links_)
    link.opened.reset();
}

void NavSensorSuite::consume(NavStream stream, const std::uint8_t* data, std::size_t size,
                             double receive_time, ImuQueue& imu, AidingQueue& aiding) noexcept {
  const int index = static_cast<int>(stream);
  if (index < 0 || index >= kNavStreamCount)
    return;
  if (!configured(stream)) {
    ++unrouted_[index];
    return;
  }
  if (stream == NavStream::kImu) {
    imu_->consume(data, size, receive_time, imu, aiding);
  } else if (stream == NavStream::kDvl) {
    dvl_->consume(data, size, receive_time, aiding);
  } else {
    nmea_[index - kFirstNmea]->consume(data, size, receive_time, aiding);
  }
}

bool NavSensorSuite::configured(NavStream stream) const noexcept {
  return config_.link(stream) != nullptr;
}

NavCounters NavSensorSuite::counters(NavStream stream) const noexcept {
  NavCounters out;
  const int index = static_cast<int>(stream);
  if (index < 0 || index >= kNavStreamCount)
    return out;
  if (!configured(stream)) {
    out.add("unrouted", unrouted_[index]);
    return out;
  }
  if (stream == NavStream::kImu) {
    out.add("samples", imu_->stats().samples);
    out.add("malformed", imu_->stats().malformed);
    out.add("ignored", imu_->stats().ignored);
    addFramer(imu_->framer(), out);
  } else if (stream == NavStream::kDvl) {
    const DvlDriverStats& s = dvl_->stats();
    out.add("samples", s.samples);
    out.add("no_bottom_track", s.no_bottom_track);
    out.add("unsupported_coordinates", s.unsupported_coordinates);
    out.add("beam_angle_mismatch", s.beam_angle_mismatch);
    if (config_.dvl->link.format == NavFormat::kPd6) {
      for (int i = 0; i < kPd6RejectCount; ++i)
        out.add(kPd6Rejects[i], dvl_->pd6().rejects()[i]);
    } else {
      out.add("ensembles", dvl_->pd0().ensembles());
      for (int i = 0; i < kPd0RejectCount; ++i)
        out.add(kPd0Rejects[i], dvl_->pd0().rejects()[i]);
    }
  } else {
    addNmea(*nmea_[index - kFirstNmea], out);
  }
  return out;
}

}  // namespace uvms::drivers
