#include "drivers/nav/nav_recording.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "tests/support/allocation_counter.hpp"

namespace uvms::drivers {
namespace {

namespace fs = std::filesystem;

class NavRecordingTest : public ::testing::Test {
 protected:
  void SetUp() override {
    path_ = fs::path(::testing::TempDir()) /
            ("nav_recording_" +
             std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + ".txt");
  }
  void TearDown() override { fs::remove(path_); }

  std::string slurp() const {
    std::ifstream in(path_);
    std::stringstream text;
    text << in.rdbuf();
    return text.str();
  }
  void writeText(const std::string& text) const { std::ofstream(path_) << text; }
  std::vector<NavRecord> readAll() const {
    NavRecordingReader reader(path_.string());
    std::vector<NavRecord> records;
    NavRecord r;
    while (reader.next(r))
      records.push_back(r);
    return records;
  }
  // The message of the error reading the file throws.
  std::string readError() const {
    try {
      (void)readAll();
    } catch (const NavRecordingError& e) {
      return e.what();
    }
    ADD_FAILURE() << "read without error";
    return "";
  }

  fs::path path_;
};

TEST_F(NavRecordingTest, WritesTheDocumentedLinesAndReadsThemBack) {
  const std::vector<std::uint8_t> small{0x7F, 0x7F, 0x00, 0xAB};
  std::vector<std::uint8_t> large(kMaxRecordBytes);
  for (std::size_t i = 0; i < large.size(); ++i)
    large[i] = static_cast<std::uint8_t>(i * 7);
  {
    NavRecordingWriter writer(path_.string());
    EXPECT_TRUE(writer.write(12.5, NavStream::kDvl, small.data(), small.size()));
    EXPECT_TRUE(writer.write(12.5, NavStream::kImu, large.data(), large.size()));
    EXPECT_TRUE(writer.write(1436509052.249713, NavStream::kDepth, small.data(), 1));
    EXPECT_TRUE(writer.flush());
    EXPECT_EQ(writer.failures(), 0u);
  }
  const std::string text = slurp();
  EXPECT_THAT(text, ::testing::StartsWith("# uvms navigation recording"));
  EXPECT_THAT(text, ::testing::HasSubstr("\n12.500000 dvl 7F7F00AB\n"));
  EXPECT_THAT(text, ::testing::HasSubstr("\n1436509052.249713 depth 7F\n"));
  const std::vector<NavRecord> records = readAll();
  ASSERT_EQ(records.size(), 3u);
  EXPECT_EQ(records[0].stream, NavStream::kDvl);
  EXPECT_DOUBLE_EQ(records[0].receive_time, 12.5);
  EXPECT_EQ(records[0].bytes, small);
  EXPECT_EQ(records[0].line, 2u);
  EXPECT_EQ(records[1].stream, NavStream::kImu);
  EXPECT_EQ(records[1].bytes, large);
  EXPECT_DOUBLE_EQ(records[2].receive_time, 1436509052.249713);
  EXPECT_EQ(records[2].stream, NavStream::kDepth);
}

TEST_F(NavRecordingTest, TheWriterRefusesWhatCouldNotBeReadBack) {
  const std::vector<std::uint8_t> bytes(kMaxRecordBytes + 1, 0x55);
  NavRecordingWriter writer(path_.string());
  EXPECT_TRUE(writer.write(2.0, NavStream::kGps, bytes.data(), 3));
  EXPECT_FALSE(writer.write(1.0, NavStream::kGps, bytes.data(), 3));  // earlier
  EXPECT_FALSE(writer.write(3.0, NavStream::kGps, bytes.data(), 0));
  EXPECT_FALSE(writer.write(3.0, NavStream::kGps, bytes.data(), bytes.size()));
  EXPECT_FALSE(
      writer.write(std::numeric_limits<double>::quiet_NaN(), NavStream::kGps, bytes.data(), 3));
  EXPECT_EQ(writer.failures(), 4u);
  EXPECT_TRUE(writer.flush());
  EXPECT_EQ(readAll().size(), 1u);
}

TEST_F(NavRecordingTest, SkipsCommentsAndAcceptsCrLfAndLowerCaseHex) {
  writeText("# a dive\n\n   \n1.0 ahrs 24ab\r\n\t2.000001\tgps  0D0a \n# end\n");
  const std::vector<NavRecord> records = readAll();
  ASSERT_EQ(records.size(), 2u);
  EXPECT_EQ(records[0].bytes, (std::vector<std::uint8_t>{0x24, 0xAB}));
  EXPECT_EQ(records[0].line, 4u);
  EXPECT_EQ(records[1].stream, NavStream::kGps);
  EXPECT_DOUBLE_EQ(records[1].receive_time, 2.000001);
  EXPECT_EQ(records[1].bytes, (std::vector<std::uint8_t>{0x0D, 0x0A}));
}

TEST_F(NavRecordingTest, MalformedLinesAreErrorsNamingFileAndLine) {
  const std::string good = "# header\n1.0 imu 24\n";
  const std::vector<std::pair<std::string, std::string>> cases{
      {"x1.0 imu 24", "receive time"},
      {"nan imu 24", "receive time"},
      {"2.0 usbl 24", "unknown stream"},
      {"2.0 imu 241", "odd number"},
      {"2.0 imu 2G", "not hex"},
      {"2.0 imu", "expected <receive_time_s> <stream> <hex bytes>"},
      {"2.0 imu 24 25", "expected"},
      {"0.5 imu 24", "goes back"},
      {"2.0 imu " + std::string(2 * kMaxRecordBytes + 2, 'A'), "more bytes"},
  };
  for (const auto& [line, reason] : cases) {
    writeText(good + line + "\n");
    const std::string error = readError();
    EXPECT_THAT(error, ::testing::HasSubstr(path_.string() + ":3: ")) << line;
    EXPECT_THAT(error, ::testing::HasSubstr(reason)) << line;
  }
}

TEST_F(NavRecordingTest, FilesThatCannotBeOpenedAreErrorsNamingThem) {
  const std::string missing = (path_.parent_path() / "no_such_dir" / "x.txt").string();
  EXPECT_THAT([&] { NavRecordingWriter w(missing); },
              ::testing::ThrowsMessage<NavRecordingError>(::testing::HasSubstr(missing)));
  EXPECT_THAT([&] { NavRecordingReader r(missing); },
              ::testing::ThrowsMessage<NavRecordingError>(::testing::HasSubstr(missing)));
}

TEST_F(NavRecordingTest, WritingAllocatesNothing) {
  const std::vector<std::uint8_t> bytes(300, 0x42);
  NavRecordingWriter writer(path_.string());
  ASSERT_TRUE(writer.write(0.0, NavStream::kDvl, bytes.data(), bytes.size()));
  const ::uvms::testing::AllocationCounter counter;
  for (int i = 1; i <= 100; ++i)
    EXPECT_TRUE(writer.write(0.01 * i, NavStream::kDvl, bytes.data(), bytes.size()));
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace uvms::drivers
