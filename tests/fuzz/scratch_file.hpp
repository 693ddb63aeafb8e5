#pragma once

// The loaders that only take a path (navigation recordings, FRAMES.csv)
// read the fuzz input from a file: one per process, rewritten for every
// input, in the temporary directory, removed at exit.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <unistd.h>

namespace uvms::fuzz {

class ScratchFile {
 public:
  /// `name` ends the file name ("FRAMES.csv"): some loaders expect it.
  explicit ScratchFile(const std::string& name)
      : directory_(std::filesystem::temp_directory_path() /
                   ("uvms_fuzz_" + std::to_string(::getpid()))),
        path_((directory_ / name).string()) {
    std::filesystem::create_directories(directory_);
  }
  ~ScratchFile() {
    std::error_code ignored;
    std::filesystem::remove_all(directory_, ignored);
  }
  ScratchFile(const ScratchFile&) = delete;
  ScratchFile& operator=(const ScratchFile&) = delete;

  /// Replaces the file's content; aborts if it cannot (the target would
  /// otherwise fuzz a stale file).
  const std::string& write(const std::uint8_t* data, std::size_t size) const {
    std::FILE* file = std::fopen(path_.c_str(), "wb");
    if (file == nullptr || (size > 0 && std::fwrite(data, 1, size, file) != size) ||
        std::fclose(file) != 0) {
      std::perror(path_.c_str());
      std::abort();
    }
    return path_;
  }

 private:
  std::filesystem::path directory_;
  std::string path_;
};

}  // namespace uvms::fuzz
