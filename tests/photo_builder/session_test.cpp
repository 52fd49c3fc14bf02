// The session folder: what the file names (or photos.txt) say, and every way they can be wrong.

#include "rosto/photo_builder/session.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "rosto/core/error.hpp"
#include "support/tables.hpp"
#include "support/temp_dir.hpp"

namespace rosto::photo_builder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

void touch(const std::filesystem::path& file) {
    std::ofstream(file) << "x";
}

std::string errorOf(const std::filesystem::path& dir) {
    try {
        readSession(dir, test::shippedTables());
    } catch (const core::InputError& e) {
        return e.what();
    }
    return "";
}

TEST(Session, NumbersAndVisemeNamesSayWhichPhotoIsWhich) {
    test::TempDir dir;
    touch(dir.path() / "base.JPG");
    for (int i = 1; i <= 34; ++i) {
        if (i != 2 && i != 15 && i != 1) {
            touch(dir.path() / ((i < 10 ? "0" : "") + std::to_string(i) + ".jpg"));
        }
    }
    touch(dir.path() / "repouso.png");  // 1, the rest pose
    touch(dir.path() / "P1.jpeg");      // 2
    touch(dir.path() / "ʃ2.jpg");       // 15
    touch(dir.path() / "notas.txt");
    touch(dir.path() / "IMG_0001.jpg");
    touch(dir.path() / "sorriso.jpg");
    const auto& tables = test::shippedTables();
    const PhotoSession s = readSession(dir.path(), tables);
    EXPECT_EQ(s.base.filename(), "base.JPG");
    EXPECT_EQ(s.smile.filename(), "sorriso.jpg");
    EXPECT_TRUE(s.eyesClosed.empty());
    EXPECT_EQ(s.visemes[static_cast<size_t>(*tables.findViseme("#"))].filename(), "repouso.png");
    EXPECT_EQ(s.visemes[static_cast<size_t>(*tables.findViseme("p1"))].filename(), "P1.jpeg");
    EXPECT_EQ(s.visemes[static_cast<size_t>(*tables.findViseme("ʃ2"))].filename(), "ʃ2.jpg");
    EXPECT_EQ(s.visemes[static_cast<size_t>(*tables.findViseme("o"))].filename(), "34.jpg");
    ASSERT_EQ(s.notUsed.size(), 2u);
    EXPECT_THAT(s.notUsed[0], HasSubstr("IMG_0001.jpg: the name is neither"));
    EXPECT_THAT(s.notUsed[1], HasSubstr("notas.txt: not a photo"));
}

TEST(Session, NamesEveryMissingVisemeAndTheMissingBase) {
    test::TempDir dir;
    for (int i = 1; i <= 34; ++i) {
        if (i != 7 && i != 29) {
            touch(dir.path() / (std::to_string(i) + ".png"));
        }
    }
    const std::string error = errorOf(dir.path());
    EXPECT_THAT(error, HasSubstr("no base face (base.jpg or base.png"));
    EXPECT_THAT(error, HasSubstr("2 visemes have no photo: 07 <t2>, 29 <ɐ>"));
}

TEST(Session, AVisemeGivenTwiceIsAnError) {
    test::TempDir dir;
    touch(dir.path() / "base.jpg");
    for (int i = 1; i <= 34; ++i) {
        touch(dir.path() / (std::to_string(i) + ".png"));
    }
    touch(dir.path() / "p1.jpg");
    EXPECT_THAT(errorOf(dir.path()), HasSubstr("viseme 02 <p1> is given twice: 2.png and p1.jpg"));
}

TEST(Session, AManifestSaysWhichIsWhichWithLineNumbersInItsErrors) {
    test::TempDir dir;
    std::ofstream manifest(dir.path() / "photos.txt");
    manifest << "; sessão de 01/12\nbase IMG_0100.jpg\n";
    touch(dir.path() / "IMG_0100.jpg");
    for (int i = 1; i <= 34; ++i) {
        touch(dir.path() / ("IMG_" + std::to_string(200 + i) + ".jpg"));
        manifest << i << " IMG_" << 200 + i << ".jpg\n";
    }
    manifest.close();
    const auto& tables = test::shippedTables();
    const PhotoSession s = readSession(dir.path(), tables);
    EXPECT_EQ(s.base.filename(), "IMG_0100.jpg");
    EXPECT_EQ(s.visemes[static_cast<size_t>(*tables.findViseme("a"))].filename(), "IMG_226.jpg");

    std::ofstream(dir.path() / "photos.txt", std::ios::app)
        << "zz IMG_0100.jpg\n3 falta.jpg\nbase\n";
    const std::string error = errorOf(dir.path());
    EXPECT_THAT(error, HasSubstr("photos.txt:37: 'zz' is neither base"));
    EXPECT_THAT(error, HasSubstr("photos.txt:38: falta.jpg: no such photo"));
    EXPECT_THAT(error, HasSubstr("photos.txt:39: expected 'base FILE'"));
}

TEST(Session, AFolderThatIsNotThereIsNamed) {
    test::TempDir dir;
    EXPECT_THAT(errorOf(dir.path() / "fotos"), HasSubstr("photo folder not found"));
}

TEST(HandPoints, ReadsTheLandmarksFormatAndNamesBadLines) {
    test::TempDir dir;
    const auto file = dir.path() / "pontos.tsv";
    std::ofstream(file) << "file\tpoint\tx\ty\nfotos/07.jpg\t1\t10.5\t20\n07.jpg\t68\t11\t21\n";
    const HandPoints points = readHandPoints(file);
    ASSERT_EQ(points.count("07.jpg"), 1u) << "keyed by the file's name, not its folder";
    EXPECT_DOUBLE_EQ(points.at("07.jpg")[0]->x, 10.5);
    EXPECT_DOUBLE_EQ(points.at("07.jpg")[67]->y, 21);
    EXPECT_FALSE(points.at("07.jpg")[1].has_value());
    const auto errorFor = [&](const std::string& content) {
        std::ofstream(file) << content;
        try {
            readHandPoints(file);
        } catch (const core::InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    EXPECT_THAT(errorFor("a.jpg\t69\t1\t1\n"),
                HasSubstr(":1: point '69': expected a number from 1 to 68"));
    EXPECT_THAT(errorFor("a.jpg\t1\t1\n"), HasSubstr(":1: expected 'file<TAB>point<TAB>x<TAB>y'"));
    EXPECT_THAT(errorFor("a.jpg\t1\tnan\t1\n"), HasSubstr("x 'nan': expected a pixel coordinate"));
    EXPECT_THAT(errorFor("a.jpg\t1\t1\t1e9\n"), HasSubstr("y '1e9'"));
    std::string many;
    for (int i = 0; i <= 1000; ++i) {
        many += std::to_string(i) + ".jpg\t1\t1\t1\n";
    }
    EXPECT_THAT(errorFor(many), HasSubstr(":1001: points for more than 1000 photos"));
    EXPECT_THAT(errorFor("a.jpg\t2\t1\t1\na.jpg\t2\t3\t3\n"),
                HasSubstr(":2: a.jpg: point 2 is given twice"));
}

}  // namespace
}  // namespace rosto::photo_builder
