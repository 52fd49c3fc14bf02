// rosto say --out: the command's side of video export (the encoder is video_export's tests).

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rosto/core/file_io.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;

// An MP4 file starts with its 'ftyp' box.
bool looksLikeMp4(const std::filesystem::path& file) {
    const std::string bytes = core::readFile(file);
    return bytes.size() > 12 && bytes.compare(4, 4, "ftyp") == 0;
}

TEST(SayVideo, RefusesToOverwriteWithoutForce) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "mine.mp4";
    std::ofstream(mp4) << "precious";
    const auto r = run({"say", "Olá", "--out", mp4.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("already exists; refusing to overwrite it (use --force)"));
    std::ifstream in(mp4);
    std::string kept;
    in >> kept;
    EXPECT_EQ(kept, "precious");
    EXPECT_EQ(run({"say", "Olá", "--out", mp4.string(), "--force"}).status, 0);
    EXPECT_TRUE(looksLikeMp4(mp4));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "mine.mp4.partial.mp4"));
}

// Every argument is checked before any file is looked at: the output named here exists in the
// test's folder and would be refused, yet each call fails for its own argument.
TEST(SayVideo, BadArgumentsAreReportedBeforeAnyFileIsTouched) {
    test::TempDir dir;
    const std::string mp4 = (dir.path() / "x.mp4").string();
    std::ofstream(mp4) << "precious";
    const auto fps = run({"say", "Olá", "--out", mp4, "--fps", "241"});
    EXPECT_EQ(fps.status, 2);
    EXPECT_THAT(
        fps.err,
        HasSubstr("--fps: expected frames per second as a number from 1 to 240, found '241'"));
    const auto size = run({"say", "Olá", "--out", mp4, "--size", "big"});
    EXPECT_EQ(size.status, 2);
    EXPECT_THAT(size.err, HasSubstr("--size: expected WIDTHxHEIGHT"));
    const auto timing = run({"say", "--audio", "a.wav", "--out", mp4});
    EXPECT_EQ(timing.status, 2);
    EXPECT_THAT(timing.err, HasSubstr("needs its timing"));
    EXPECT_THAT(run({"say", "Olá"}).err,
                HasSubstr("give --wav OUT.wav, --out OUT.mp4 and/or --play"));
    EXPECT_EQ(core::readFile(mp4), "precious");
}

}  // namespace
}  // namespace rosto::cli
