#pragma once

#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>

namespace rosto::test {

// A fresh folder under the system temp directory, removed when the object goes away.
class TempDir {
  public:
    TempDir() {
        static std::atomic<int> counter{0};
        path_ = std::filesystem::temp_directory_path() /
                ("rosto-test-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
        std::filesystem::remove_all(path_);
        std::filesystem::create_directories(path_);
    }
    // ROSTO_KEEP_TEST_DIRS=1 keeps the folders, to look at what a test made.
    ~TempDir() {
        if (const char* keep = std::getenv("ROSTO_KEEP_TEST_DIRS"); keep && *keep == '1') {
            std::cerr << "kept: " << path_.string() << "\n";
            return;
        }
        std::error_code ec;
        std::filesystem::remove_all(path_, ec);
    }
    TempDir(const TempDir&) = delete;
    TempDir& operator=(const TempDir&) = delete;

    const std::filesystem::path& path() const { return path_; }

  private:
    std::filesystem::path path_;
};

}  // namespace rosto::test
