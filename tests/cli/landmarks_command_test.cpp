// rosto landmarks on Debian's face photos, and rosto capture-guide: what a photographer reads.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "rosto/synth/png_io.hpp"
#include "support/cli_run.hpp"
#include "support/temp_dir.hpp"

namespace rosto::cli {
namespace {

using test::run;
using ::testing::HasSubstr;
using ::testing::StartsWith;

const std::filesystem::path kFaces = "/usr/share/doc/libdlib19.1/examples/faces";
const std::filesystem::path kModel = "/usr/share/dlib/shape_predictor_68_face_landmarks.dat";

TEST(Landmarks, PrintsSixtyEightPointsPerPhoto) {
    const auto photo = kFaces / "2008_002470.jpg";  // one face, box at 274,181 52x53
    if (!std::filesystem::exists(photo) || !std::filesystem::exists(kModel)) {
        GTEST_SKIP() << "needs libdlib-dev's example faces and libdlib-data's model";
    }
    const auto r = run({"landmarks", photo.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream rows(r.out);
    std::string line;
    std::getline(rows, line);
    EXPECT_EQ(line, "file\tpoint\tx\ty");
    int count = 0;
    while (std::getline(rows, line)) {
        ++count;
        EXPECT_THAT(line, StartsWith(photo.string() + "\t" + std::to_string(count) + "\t"));
        std::istringstream fields(line.substr(photo.string().size() + 1));
        int point = 0;
        double x = 0;
        double y = 0;
        fields >> point >> x >> y;
        EXPECT_GT(x, 260);  // on the face
        EXPECT_LT(x, 340);
        EXPECT_GT(y, 170);
        EXPECT_LT(y, 250);
    }
    EXPECT_EQ(count, 68);
}

// The other photos are still given; the one without a face is named, and the status is 2.
TEST(Landmarks, APhotoWithoutAFaceIsNamedAndTheStatusSaysSo) {
    const auto photo = kFaces / "2008_002470.jpg";
    if (!std::filesystem::exists(photo) || !std::filesystem::exists(kModel)) {
        GTEST_SKIP() << "needs libdlib-dev's example faces and libdlib-data's model";
    }
    test::TempDir dir;
    const auto wall = dir.path() / "parede.png";
    synth::RgbaImage grey(320, 240);
    std::fill(grey.pixels.begin(), grey.pixels.end(), uint8_t{128});
    synth::writePng(wall, grey);
    const auto r = run({"landmarks", wall.string(), photo.string()});
    EXPECT_EQ(r.status, 2);
    EXPECT_THAT(r.err, HasSubstr("parede.png: no face found"));
    EXPECT_THAT(r.err, HasSubstr("1 of 2 photos have no face"));
    EXPECT_THAT(r.out, HasSubstr(photo.string() + "\t68\t"));
}

// The session guide as a table on standard output, or a printable page with the built-in
// presenter's mouths as the examples.
TEST(CaptureGuide, PrintsTheTableAndWritesThePage) {
    const auto text = run({"capture-guide"});
    ASSERT_EQ(text.status, 0) << text.err;
    EXPECT_THAT(text.out, HasSubstr("foto\tvisema\tdiga\tsegure\n"));
    EXPECT_THAT(text.out, HasSubstr("03.jpg\tp2\tupu\to p de 'upu'"));
    test::TempDir dir;
    const auto page = dir.path() / "guia.html";
    const auto html = run({"capture-guide", "--html", page.string()});
    ASSERT_EQ(html.status, 0) << html.err;
    std::ifstream in(page);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_THAT(bytes, HasSubstr("<h1>Sessão de fotos para um apresentador</h1>"));
    size_t images = 0;
    for (size_t at = bytes.find("<img"); at != std::string::npos; at = bytes.find("<img", at + 1)) {
        ++images;
    }
    EXPECT_EQ(images, 34u);
}

// make-presenter --proportions: a line per ratio with Ana's value, the canons' and the photos',
// then dlib's frontal face on every picture of her.
TEST(MakePresenterProportions, ALineARatioThenOneFrontalFaceOnEveryPicture) {
    const auto r = run({"make-presenter", "--proportions"});
    ASSERT_EQ(r.status, 0) << r.err;
    std::istringstream lines(r.out);
    std::vector<std::string> ratios;
    for (std::string line; std::getline(lines, line);) {
        if (line.find(", adult ") != std::string::npos) {
            ratios.push_back(line);
        }
    }
    ASSERT_EQ(ratios.size(), 5u) << r.out;
    EXPECT_THAT(ratios[0], ::testing::MatchesRegex(
                               "  eye fissure / intercanthal width \\(37-40 / 40-43\\): "
                               "[0-9]\\.[0-9]{2}, adult 1\\.00 \\([+-][0-9]+ %\\), real photos "
                               "0\\.66 \\[[0-9]\\.[0-9]{2}\\].*"));
    EXPECT_THAT(r.out, HasSubstr("one frontal face (yaw and roll <= 5 degrees) on 36 of 36 "
                                 "pictures (rest, eyes closed, 34 visemes)"));
    EXPECT_NE(run({"make-presenter", "--proportions", "--out", "x"}).status, 0)
        << "one of --out, --fidelity, --proportions";
}

// make-presenter --one-photo: the presenter's rest face alone built as a portrait, each made
// viseme against the drawn one; a line a viseme, the one-photo line, and the sheet of the worst.
TEST(MakePresenterOnePhoto, ALineAVisemeTheSummaryAndTheSheetOfTheWorst) {
    test::TempDir dir;
    const auto sheet = dir.path() / "one-photo.png";
    const auto r = run({"make-presenter", "--one-photo", sheet.string()});
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_THAT(r.out, HasSubstr("\n  a   psnr "));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(r.out, m,
                                  std::regex("one-photo: visemes=33 mean_psnr_db=([0-9.]+) "
                                             "worst_psnr_db=([0-9.]+) worst=\\S+ "
                                             "mean_contour_px=([0-9.]+)  \\(the drawing's lip "
                                             "points\\)\\n")))
        << r.out;
    // what the build reaches, with room: a made mouth that went wrong falls far below
    EXPECT_GT(std::stod(m[1]), 24.0);
    EXPECT_GT(std::stod(m[2]), 15.0);
    EXPECT_LT(std::stod(m[3]), 4.0);
    const synth::RgbaImage png = synth::readPngRgba(sheet);
    EXPECT_EQ(png.height % 4, 0);
    EXPECT_GT(png.width, png.height / 4 * 2);
    EXPECT_THAT(r.out, HasSubstr("(made | drawn | difference x4):"));
    EXPECT_TRUE(
        std::regex_search(r.out, std::regex("one-photo: visemes=33 .*  \\(dlib's points\\)")));
    EXPECT_NE(run({"make-presenter", "--one-photo", sheet.string()}).status, 0)
        << "an existing sheet is not overwritten";
}

}  // namespace
}  // namespace rosto::cli
