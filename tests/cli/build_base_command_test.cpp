// rosto build-base as an operator runs it: what it refuses, what it writes, and that the base it
// writes is one the other commands take with --base.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>
#include <iterator>

#include "rosto/photo_builder/landmarks.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/png_io.hpp"
#include "rosto/ui/photo.hpp"
#include "support/cli_run.hpp"
#include "support/photo_session.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;

const std::string kConsent = "Retrato de teste CC0 1.0 (MAX-Facial-Recognizer), só para testes";

// A session of the test portrait in `dir`/fotos.
void writeSession(const std::filesystem::path& dir) {
    const photo_builder::LandmarkDetector detector;
    const synth::RgbaImage portrait = ui::loadPhoto(test::testFace("luciano.png")).image;
    const auto& tables = test::shippedTables();
    const synth::ImageBase shapes = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables);
    test::writeSession(portrait, detector.detect(portrait).at(0).points, shapes, tables,
                       dir / "fotos");
}

TEST(BuildBaseCommand, RefusesWithoutConsentBeforeReadingAPhoto) {
    test::TempDir dir;
    const auto r = run(
        {"build-base", (dir.path() / "fotos").string(), "--out", (dir.path() / "base").string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("--consent is required"));
    EXPECT_THAT(r.err, HasSubstr("LGPD"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "base"));
}

TEST(BuildBaseCommand, NamesEveryMissingPhotoAndWritesNothing) {
    test::TempDir dir;
    std::filesystem::create_directories(dir.path() / "fotos");
    std::ofstream(dir.path() / "fotos" / "base.jpg") << "x";
    const auto r = run({"build-base", (dir.path() / "fotos").string(), "--out",
                        (dir.path() / "base").string(), "--consent", kConsent});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("34 visemes have no photo: 01 <#>, 02 <p1>"));
    EXPECT_THAT(r.err, HasSubstr("34 <o>"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "base"));
}

TEST(BuildBaseCommand, BuildsABaseTheOtherCommandsTake) {
    test::TempDir dir;
    writeSession(dir.path());
    const std::string photos = (dir.path() / "fotos").string();
    const std::string out = (dir.path() / "luciano").string();
    const auto r = run({"build-base", photos, "--out", out, "--name", "Luciano", "--consent",
                        kConsent, "--voice", "m3"});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("result:    built; 0 errors, 0 warnings"));
    EXPECT_THAT(r.out, HasSubstr("image base written to " + out));
    std::ifstream manifest(dir.path() / "luciano" / "manifest.txt");
    const std::string text((std::istreambuf_iterator<char>(manifest)),
                           std::istreambuf_iterator<char>());
    EXPECT_THAT(text, HasSubstr("presenter Luciano\n"));
    EXPECT_THAT(text, HasSubstr("consent   " + kConsent + "\n"));
    EXPECT_THAT(text, HasSubstr("voice     m3\n"));
    EXPECT_THAT(text, HasSubstr("source    photos in "));

    const auto frames = run(
        {"render", "--phones", std::string(ROSTO_SOURCE_CONFIG_DIR) + "/samples/ola-bom-dia.phones",
         "--base", out, "--fps", "25", "--frames", (dir.path() / "frames").string()});
    EXPECT_EQ(frames.status, 0) << frames.err;

    // Again: the base is kept unless --force; a failed build leaves it as it was.
    const auto again = run({"build-base", photos, "--out", out, "--consent", kConsent});
    EXPECT_EQ(again.status, 2);
    EXPECT_THAT(again.err, HasSubstr("already exists; refusing to overwrite"));
    synth::RgbaImage blank(400, 400);
    std::filesystem::remove(dir.path() / "fotos" / "07.png");
    synth::writePng(dir.path() / "fotos" / "07.png", blank);
    const auto failed = run({"build-base", photos, "--out", out, "--consent", "outra", "--force"});
    EXPECT_EQ(failed.status, 2);
    EXPECT_THAT(failed.err, HasSubstr("ERROR  07.png (07 <t2>): no face found"));
    EXPECT_THAT(failed.err,
                HasSubstr("not built (1 error in the report above); nothing was written"));
    EXPECT_EQ(synth::loadImageBase(out, test::shippedTables()).consent, kConsent)
        << "the base that was there is untouched";
}

// --portrait: one photo gives a base that render takes; --eyes-closed gives it its blink (here
// the portrait itself, whose eyes are open: warned of); a session and a portrait at once, or
// neither, or --eyes-closed with a session, is refused before anything is read.
TEST(BuildBaseCommand, OnePortraitBuildsABaseTheOtherCommandsTake) {
    test::TempDir dir;
    const std::string out = (dir.path() / "luciano").string();
    const auto r = run({"build-base", "--portrait", test::testFace("luciano.png").string(), "--out",
                        out, "--consent", kConsent});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("result:    built; 0 errors, 2 warnings"));
    EXPECT_THAT(r.out, HasSubstr("luciano.png (portrait): the face is small"));
    EXPECT_THAT(r.out, HasSubstr("luciano.png (portrait): the eyes' whites show too little"));
    EXPECT_THAT(r.out, HasSubstr("measures on the photo: the teeth"));
    EXPECT_THAT(r.out, HasSubstr("luciano.png\t26 <a> (made)"));
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "luciano" / "contact-sheet.png"));
    EXPECT_TRUE(std::filesystem::exists(dir.path() / "luciano" / "eyes-closed.png"));
    const auto frames = run(
        {"render", "--phones", std::string(ROSTO_SOURCE_CONFIG_DIR) + "/samples/ola-bom-dia.phones",
         "--base", out, "--fps", "25", "--frames", (dir.path() / "frames").string()});
    EXPECT_EQ(frames.status, 0) << frames.err;

    const auto both = run({"build-base", (dir.path() / "fotos").string(), "--portrait",
                           test::testFace("luciano.png").string(), "--out",
                           (dir.path() / "b").string(), "--consent", kConsent});
    EXPECT_EQ(both.status, 2);
    EXPECT_THAT(both.err, HasSubstr("give either PHOTOS_DIR (a photo session) or --portrait"));
    EXPECT_EQ(
        run({"build-base", "--out", (dir.path() / "c").string(), "--consent", kConsent}).status, 2);

    const std::string face = test::testFace("luciano.png").string();
    const auto blink = run({"build-base", "--portrait", face, "--eyes-closed", face, "--out",
                            (dir.path() / "d").string(), "--consent", kConsent});
    ASSERT_EQ(blink.status, 0) << blink.err;
    EXPECT_THAT(blink.out, HasSubstr("luciano.png (eyes closed): the eyes look open"));
    EXPECT_THAT(blink.out, Not(HasSubstr("eyes closed (made)")));
    const auto withSession =
        run({"build-base", (dir.path() / "fotos").string(), "--eyes-closed", face, "--out",
             (dir.path() / "e").string(), "--consent", kConsent});
    EXPECT_EQ(withSession.status, 2);
    EXPECT_THAT(withSession.err, HasSubstr("--eyes-closed goes with --portrait"));
    const auto missing =
        run({"build-base", "--portrait", face, "--eyes-closed", (dir.path() / "nada.jpg").string(),
             "--out", (dir.path() / "f").string(), "--consent", kConsent});
    EXPECT_EQ(missing.status, 2);
    EXPECT_THAT(missing.err, HasSubstr("nada.jpg (eyes closed): cannot open file"));
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "f"));
}

}  // namespace
}  // namespace rosto::cli
