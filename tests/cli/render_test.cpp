// `rosto render`: frames, contact sheet, and never destroying what the user has.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <fstream>
#include <sstream>

#include "rosto/cli/cli.hpp"
#include "rosto/synth/head_motion.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/transcription.hpp"
#include "support/cli_run.hpp"
#include "support/scoped_env.hpp"
#include "support/synthetic_base.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;
namespace fs = std::filesystem;

constexpr const char* kPato = "# 100\np 60\na 130\nt 50\nʊ 90\n# 110\n";  // 540 ms

class RenderCommand : public ::testing::Test {
  protected:
    void SetUp() override {
        const auto tables = synth::PhoneticTables::load(std::string(ROSTO_SOURCE_CONFIG_DIR) +
                                                        "/phonetics/pt-br.visemes");
        base = (temp.path() / "base").string();
        synth::saveImageBase(test::makeSyntheticBase(tables, {160, 200, 40, 100, 80, 70}), tables,
                             base);
        phones = (temp.path() / "pato.phones").string();
        std::ofstream(phones) << kPato;
    }

    static size_t countFrames(const fs::path& dir) {
        size_t n = 0;
        for (const auto& e : fs::directory_iterator(dir)) {
            n += e.path().filename().string().rfind("frame_", 0) == 0;
        }
        return n;
    }

    test::TempDir temp;
    std::string base;
    std::string phones;
};

TEST_F(RenderCommand, WritesCeilDurationTimesFpsFrames) {
    const auto frames = temp.path() / "frames";
    const auto r = run(
        {"render", "--phones", phones, "--base", base, "--fps", "25", "--frames", frames.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_EQ(countFrames(frames), 14u);  // ceil(0.54 s × 25) = ceil(13.5)
    EXPECT_TRUE(fs::exists(frames / "frame_00000.png"));
    EXPECT_TRUE(fs::exists(frames / "frame_00013.png"));
    const synth::RgbaImage first = synth::readPngRgba(frames / "frame_00000.png");
    EXPECT_EQ(first.width, 160);
    EXPECT_EQ(first.height, 200);
    EXPECT_THAT(r.out, HasSubstr("14 frames (540 ms at 25 fps)"));

    const auto exact = temp.path() / "exact";
    ASSERT_EQ(run({"render", "--phones", phones, "--base", base, "--fps", "50", "--frames",
                   exact.string()})
                  .status,
              0);
    EXPECT_EQ(countFrames(exact), 27u);  // 0.54 × 50 = 27 exactly: no extra frame
}

// Issue 47: the head moves with the speech over still shoulders; --still-head gives the
// renderer's frames byte for byte (what render wrote before the head moved).
TEST_F(RenderCommand, TheHeadMovesUnlessKeptStill) {
    const auto moving = temp.path() / "moving";
    const auto still = temp.path() / "still";
    ASSERT_EQ(run({"render", "--phones", phones, "--base", base, "--fps", "25", "--frames",
                   moving.string()})
                  .status,
              0);
    const auto r = run({"render", "--phones", phones, "--base", base, "--fps", "25", "--frames",
                        still.string(), "--still-head"});
    ASSERT_EQ(r.status, 0) << r.err;
    const auto tables = synth::PhoneticTables::load(std::string(ROSTO_SOURCE_CONFIG_DIR) +
                                                    "/phonetics/pt-br.visemes");
    const synth::ImageBase loaded = synth::loadImageBase(base, tables);
    const synth::VisemeTrack track =
        synth::buildVisemeTrack(synth::parsePlainPhones(kPato, phones), tables);
    synth::Renderer renderer(loaded);
    const synth::HeadFrame head = synth::headFrameOf(loaded);
    const int headRows = static_cast<int>(head.neckY - head.band);
    const int shoulderRow = static_cast<int>(std::ceil(head.neckY + head.band)) + 1;
    ASSERT_LT(shoulderRow, loaded.face.height);
    synth::RgbaImage expected;
    for (const int i : {0, 7, 13}) {
        char name[32];
        std::snprintf(name, sizeof name, "frame_%05d.png", i);
        renderer.renderFrame(synth::poseAt(track, loaded, i * 40.0), expected);
        const synth::RgbaImage kept = synth::readPngRgba(still / name);
        EXPECT_EQ(kept.pixels, expected.pixels) << name;
        const synth::RgbaImage moved = synth::readPngRgba(moving / name);
        ASSERT_EQ(moved.width, expected.width);
        const auto rowsDiffer = [&](int from, int to) {
            long differ = 0;
            for (int y = from; y < to; ++y) {
                differ += !std::equal(moved.at(0, y), moved.at(0, y) + expected.width * 4,
                                      expected.at(0, y));
            }
            return differ;
        };
        EXPECT_GT(rowsDiffer(0, headRows), headRows / 2) << name << ": the head did not move";
        EXPECT_EQ(rowsDiffer(shoulderRow, expected.height), 0) << name << ": the shoulders moved";
    }
}

TEST_F(RenderCommand, RefusesNonEmptyOutdirAndForceKeepsOtherFiles) {
    const auto frames = temp.path() / "frames";
    fs::create_directories(frames);
    std::ofstream(frames / "notes.txt") << "mine";
    std::ofstream(frames / "frame_00003.png") << "old";
    const auto refused = run(
        {"render", "--phones", phones, "--base", base, "--fps", "25", "--frames", frames.string()});
    EXPECT_EQ(refused.status, 2);
    EXPECT_THAT(refused.err, HasSubstr("folder is not empty; refusing"));
    EXPECT_EQ(refused.out, "");
    EXPECT_EQ(countFrames(frames), 1u);

    const auto forced = run({"render", "--phones", phones, "--base", base, "--fps", "25",
                             "--frames", frames.string(), "--force"});
    ASSERT_EQ(forced.status, 0) << forced.err;
    EXPECT_EQ(countFrames(frames), 14u);
    std::ifstream notes(frames / "notes.txt");
    std::string kept;
    notes >> kept;
    EXPECT_EQ(kept, "mine");
    EXPECT_NO_THROW(synth::readPngRgba(frames / "frame_00003.png"));  // replaced by a real frame
}

TEST_F(RenderCommand, ContactSheetAndOverwriteRefusal) {
    const auto sheet = temp.path() / "sheet.png";
    const auto r = run({"render", "--base", base, "--contact-sheet", sheet.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const synth::RgbaImage image = synth::readPngRgba(sheet);
    EXPECT_GT(image.width, 7 * 200);   // 7 columns of cells
    EXPECT_GT(image.height, 5 * 150);  // 5 rows
    const auto again = run({"render", "--base", base, "--contact-sheet", sheet.string()});
    EXPECT_EQ(again.status, 2);
    EXPECT_THAT(again.err, HasSubstr("already exists; refusing to overwrite it (use --force)"));
    EXPECT_EQ(run({"render", "--base", base, "--contact-sheet", sheet.string(), "--force"}).status,
              0);
}

TEST_F(RenderCommand, BadArgumentsExit2) {
    const auto frames = (temp.path() / "f").string();
    EXPECT_THAT(run({"render", "--phones", phones, "--base", base, "--frames", frames}).err,
                HasSubstr("--fps N is required"));
    EXPECT_THAT(
        run({"render", "--phones", phones, "--base", base, "--fps", "0", "--frames", frames}).err,
        HasSubstr("--fps: expected frames per second as a number from 1 to 240"));
    EXPECT_THAT(
        run({"render", "--phones", phones, "--base", base, "--fps", "abc", "--frames", frames}).err,
        HasSubstr("found 'abc'"));
    EXPECT_THAT(run({"render", "--phones", phones, "--base", base, "--fps", "25"}).err,
                HasSubstr("--frames OUTDIR is required"));
    EXPECT_EQ(run({"render"}).status, 2);
    EXPECT_FALSE(fs::exists(frames));  // nothing created on a refused command
}

TEST_F(RenderCommand, WithoutBaseUsesTheBuiltInPresenter) {
    // whatever the user's environment says, restored afterwards
    const test::ScopedEnv noUserPresenter("ROSTO_PRESENTER_DIR", nullptr);
    const auto frames = temp.path() / "builtin";
    const auto r = run({"render", "--phones", phones, "--fps", "10", "--frames", frames.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    const synth::RgbaImage first = synth::readPngRgba(frames / "frame_00000.png");
    EXPECT_EQ(first.width, 600);  // the built-in presenter's face
    EXPECT_EQ(first.height, 800);

    const auto missing = [&] {
        const test::ScopedEnv nowhere("ROSTO_PRESENTER_DIR", (temp.path() / "nowhere").c_str());
        return run({"render", "--phones", phones, "--fps", "10", "--frames",
                    (temp.path() / "m").string()});
    }();
    // the environment points at the wrong place: an environment failure that names the variable
    EXPECT_EQ(missing.status, 1);
    EXPECT_THAT(missing.err, HasSubstr("ROSTO_PRESENTER_DIR is '"));
    EXPECT_THAT(missing.err, HasSubstr("nowhere', which has no manifest.txt"));
}

TEST_F(RenderCommand, BrokenBaseOrTranscriptionWritesNothing) {
    fs::remove(fs::path(base) / "visemes" / "12.png");
    const auto frames = temp.path() / "frames";
    const auto r = run(
        {"render", "--phones", phones, "--base", base, "--fps", "25", "--frames", frames.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("viseme 'l3': "));
    EXPECT_THAT(r.err, HasSubstr("12.png: file not found"));
    EXPECT_FALSE(fs::exists(frames));

    std::ofstream(phones) << "p 60\nQ 10\n";
    const auto bad = run(
        {"render", "--phones", phones, "--base", base, "--fps", "25", "--frames", frames.string()});
    EXPECT_EQ(bad.status, 2);
    EXPECT_THAT(bad.err, HasSubstr("pato.phones:2: unknown phone symbol 'Q'"));
}

}  // namespace
}  // namespace rosto::cli
