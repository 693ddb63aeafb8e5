// CpMeterEmulator against our CpMeterDriver over a pseudo-terminal: each new
// reading of the meter model becomes one line the driver reads back as that
// potential; nothing is sent between readings; silent and corrupt lines are
// what the driver's watchdog and checksum see.

#include "drivers/sim/emulators/cp_meter_emulator.hpp"

#include <limits>
#include <memory>

#include <gtest/gtest.h>

#include "drivers/cp/cp_meter_driver.hpp"
#include "drivers/serial/serial_port.hpp"
#include "drivers/sim/emulators/pty_port.hpp"
#include "tests/drivers/sim/emulators/emulator_test_support.hpp"
#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers::emulators {
namespace {

/// A meter whose reading the test sets.
class FakeMeter final : public CpMeterDevice {
 public:
  const char* name() const noexcept override { return "fake_meter"; }
  void start(double) override {}
  void update(double) noexcept override {}
  void stop() noexcept override {}
  DeviceHealth health() const noexcept override { return {}; }
  const CpReading& reading() const noexcept override { return reading_; }
  const char* referenceElectrode() const noexcept override { return "Ag/AgCl/seawater"; }
  void show(double now, double volts) {
    reading_.stamp = now;
    reading_.potential = volts;
    ++reading_.sequence;
  }

 private:
  CpReading reading_;
};

class CpMeterEmulatorTest : public ::testing::Test {
 protected:
  CpMeterEmulatorTest() {
    auto pty = std::make_unique<PtyPort>();
    emulator_port_ = pty.get();
    port_ = std::make_unique<SerialPort>(pty->slavePath(), 9600);
    emulator_ = std::make_unique<CpMeterEmulator>(CpLineFormat{}, meter_, std::move(pty));
    driver_ = std::make_unique<CpMeterDriver>(CpMeterConfig{}, *port_);
    driver_->start(0.0);
  }
  // One tick at `now`: the emulator sends, the wire delivers, the driver reads.
  void tick(double now) {
    emulator_->update(now);
    ASSERT_TRUE(testing::settleWire(
        [&] { driver_->update(now); },
        [&] { return emulator_port_->stats().bytes_written == port_->stats().bytes_read; }));
  }

  FakeMeter meter_;
  PtyPort* emulator_port_ = nullptr;
  std::unique_ptr<SerialPort> port_;
  std::unique_ptr<CpMeterEmulator> emulator_;
  std::unique_ptr<CpMeterDriver> driver_;
};

TEST_F(CpMeterEmulatorTest, EachNewReadingIsOneLineTheDriverReadsBack) {
  EXPECT_STREQ(emulator_->name(), "cp_meter");
  tick(0.05);
  EXPECT_EQ(emulator_->streamStats().samples, 0U);  // no reading yet
  meter_.show(0.1, -0.9512);
  tick(0.1);
  tick(0.11);  // the same reading: nothing more
  EXPECT_EQ(emulator_->streamStats().samples, 1U);
  EXPECT_EQ(driver_->reading().sequence, 1U);
  EXPECT_DOUBLE_EQ(driver_->reading().potential, -0.9512);
  meter_.show(0.2, -1.04567);
  tick(0.2);
  EXPECT_EQ(driver_->reading().sequence, 2U);
  EXPECT_DOUBLE_EQ(driver_->reading().potential, -1.0457);  // the line's 4 decimals
  EXPECT_EQ(driver_->stats().wrong_layout + driver_->stats().bad_value, 0U);
  EXPECT_EQ(driver_->health().state, DeviceState::kOk);
}

TEST_F(CpMeterEmulatorTest, AReadingTheLineCannotCarryIsCountedDropped) {
  meter_.show(0.1, std::numeric_limits<double>::quiet_NaN());
  tick(0.1);
  EXPECT_EQ(emulator_->streamStats().dropped, 1U);
  EXPECT_EQ(emulator_->streamStats().samples, 0U);
  EXPECT_EQ(emulator_port_->stats().bytes_written, 0U);
}

TEST_F(CpMeterEmulatorTest, ACorruptLineFailsTheDriversChecksum) {
  emulator_->faults().corrupt = true;
  meter_.show(0.1, -0.9);
  tick(0.1);
  EXPECT_EQ(driver_->reading().sequence, 0U);
  EXPECT_EQ(driver_->framer().rejects()[static_cast<int>(NmeaReject::kBadChecksum)], 1U);
}

TEST_F(CpMeterEmulatorTest, ASilentMeterTripsTheDriversWatchdog) {
  emulator_->faults().silent = true;
  double now = 0.0;
  for (int i = 1; i <= 60; ++i) {
    now = 0.1 * i;
    meter_.show(now, -0.9);
    tick(now);
  }
  EXPECT_EQ(emulator_->streamStats().samples, 0U);
  EXPECT_EQ(emulator_->stats().suppressed, 60U);
  EXPECT_EQ(driver_->health().state, DeviceState::kFault);  // 5 s start_timeout
}

TEST_F(CpMeterEmulatorTest, UpdatesAllocateNothing) {
  meter_.show(0.0, -0.9);
  emulator_->update(0.0);
  const ::uvms::testing::AllocationCounter counter;
  for (int i = 1; i <= 50; ++i) {
    meter_.show(0.1 * i, -0.9 - 0.001 * i);
    emulator_->update(0.1 * i);
  }
  EXPECT_EQ(counter.count(), 0U);
  EXPECT_EQ(emulator_->streamStats().samples, 51U);
}

}  // namespace
}  // namespace uvms::drivers::emulators
