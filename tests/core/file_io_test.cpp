#include "rosto/core/file_io.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>

#include "rosto/core/error.hpp"
#include "support/temp_dir.hpp"

namespace rosto::core {
namespace {

using ::testing::HasSubstr;
namespace fs = std::filesystem;

std::string messageOf(const std::function<void()>& f) {
    try {
        f();
    } catch (const InputError& e) {
        return e.what();
    }
    return "(no InputError)";
}

TEST(ReadFile, ReadsTheBytesOfARegularFile) {
    test::TempDir dir;
    const std::string bytes("a\0b\xFF\n", 5);
    std::ofstream(dir.path() / "f", std::ios::binary) << bytes;
    EXPECT_EQ(readFile(dir.path() / "f"), bytes);
}

TEST(ReadFile, NamesTheFileAndWhatIsWrong) {
    test::TempDir dir;
    const auto missing = (dir.path() / "nope.phones").string();
    EXPECT_THAT(messageOf([&] { readFile(missing); }), HasSubstr(missing + ": cannot open file"));
    EXPECT_THAT(messageOf([&] { readFile(dir.path()); }),
                HasSubstr("is a folder, expected a file"));
    const auto fifo = dir.path() / "fifo";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    EXPECT_THAT(messageOf([&] { readFile(fifo); }), HasSubstr("is not a regular file"));
}

TEST(ReadFile, RefusesAFileLargerThanItsLimit) {
    test::TempDir dir;
    std::ofstream(dir.path() / "big") << std::string(1000, 'x');
    EXPECT_THAT(messageOf([&] { readFile(dir.path() / "big", 999); }),
                HasSubstr("is 1000 bytes, more than the 999"));
    EXPECT_EQ(readFile(dir.path() / "big", 1000).size(), 1000u);
}

TEST(WriteFileAtomically, ReplacesTheFileAndLeavesNoTemporary) {
    test::TempDir dir;
    const auto file = dir.path() / "out.txt";
    std::ofstream(file) << "old";
    writeFileAtomically(file, "new");
    EXPECT_EQ(readFile(file), "new");
    EXPECT_EQ(std::distance(fs::directory_iterator(dir.path()), fs::directory_iterator()), 1);
}

TEST(WriteFileAtomically, AFailedWriteKeepsTheOldFile) {
    test::TempDir dir;
    const auto file = dir.path() / "missing-folder" / "out.txt";
    EXPECT_THROW(writeFileAtomically(file, "x"), std::runtime_error);
    EXPECT_FALSE(fs::exists(file));
    EXPECT_FALSE(fs::exists(dir.path() / "missing-folder"));
}

TEST(AtomicFile, WithoutCommitTheTemporaryIsRemovedAndTheTargetUntouched) {
    test::TempDir dir;
    const auto target = dir.path() / "video.mp4";
    std::ofstream(target) << "kept";
    fs::path temporary;
    {
        AtomicFile file(target);
        temporary = file.temporary();
        EXPECT_EQ(temporary.extension(), ".mp4");
        EXPECT_EQ(temporary.parent_path(), dir.path());
        std::ofstream(temporary) << "half";
    }
    EXPECT_FALSE(fs::exists(temporary));
    EXPECT_EQ(readFile(target), "kept");
}

}  // namespace
}  // namespace rosto::core
