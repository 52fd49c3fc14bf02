// dlib's landmarks on the face photos Debian ships with their 68 points marked
// (testing_with_face_landmarks.xml: PASCAL VOC photos; its own comment says the points come from
// the same 68-point model, so this measures our detection and coordinates against the model's
// published result, not the model against a human).

#include "rosto/photo_builder/landmarks.hpp"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <iterator>
#include <map>
#include <regex>
#include <sstream>

#include "rosto/core/error.hpp"
#include "rosto/ui/photo.hpp"
#include "support/face_photos.hpp"

namespace rosto::photo_builder {
namespace {

using ::testing::HasSubstr;

const std::filesystem::path kFaces = "/usr/share/doc/libdlib19.1/examples/faces";

struct MarkedFace {
    std::string file;
    double left = 0, top = 0, width = 0, height = 0;
    std::array<synth::Point2, kLandmarks> points{};
};

std::vector<MarkedFace> markedFaces(const std::filesystem::path& xml) {
    std::ifstream in(xml);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::vector<MarkedFace> faces;
    const std::regex image(R"(<image file='([^']+)')");
    const std::regex box(R"(<box top='(\d+)' left='(\d+)' width='(\d+)' height='(\d+)')");
    const std::regex part(R"(<part name='(\d+)' x='(-?\d+)' y='(-?\d+)'/>)");
    std::string file;
    std::istringstream lines(text);
    for (std::string line; std::getline(lines, line);) {
        std::smatch m;
        if (std::regex_search(line, m, image)) {
            file = m[1];
        } else if (std::regex_search(line, m, box)) {
            faces.push_back(
                {file, std::stod(m[2]), std::stod(m[1]), std::stod(m[3]), std::stod(m[4]), {}});
        } else if (std::regex_search(line, m, part) && !faces.empty()) {
            faces.back().points[std::stoul(m[1])] = {std::stod(m[2]), std::stod(m[3])};
        }
    }
    return faces;
}

const LandmarkDetector& detector() {
    static const LandmarkDetector d;
    return d;
}

bool haveModelAndFaces() {
    return std::filesystem::exists(kDefaultModel) &&
           std::filesystem::exists(kFaces / "testing_with_face_landmarks.xml");
}

// Mean error of the 20 lip points over every marked face, in inter-ocular distances; every face
// found. The figure is printed for the record.
TEST(Landmarks, MouthPointsOnDebiansMarkedFaces) {
    if (!haveModelAndFaces()) {
        GTEST_SKIP() << "needs " << kDefaultModel << " (libdlib-data) and " << kFaces
                     << " (libdlib-dev)";
    }
    const auto marked = markedFaces(kFaces / "testing_with_face_landmarks.xml");
    ASSERT_GE(marked.size(), 20u);
    double sum = 0;
    double worst = 0;
    int found = 0;
    std::map<std::string, std::vector<FaceLandmarks>> detected;
    for (const auto& m : marked) {
        if (!detected.count(m.file)) {
            detected[m.file] = detector().detect(ui::loadPhoto(kFaces / m.file).image);
        }
        // the detected face whose box centre is nearest the marked box's
        const FaceLandmarks* best = nullptr;
        double nearest = 1e9;
        for (const auto& f : detected[m.file]) {
            const double d = std::hypot(f.left + f.width / 2 - (m.left + m.width / 2),
                                        f.top + f.height / 2 - (m.top + m.height / 2));
            if (d < nearest) {
                nearest = d;
                best = &f;
            }
        }
        if (best == nullptr || nearest > m.width / 2) {
            ADD_FAILURE() << m.file << ": the face at " << m.left << "," << m.top
                          << " was not found";
            continue;
        }
        ++found;
        const double eyes =
            std::hypot(m.points[36].x - m.points[45].x, m.points[36].y - m.points[45].y);
        double error = 0;
        for (int i = 48; i < 68; ++i) {
            error +=
                std::hypot(best->points[i].x - m.points[i].x, best->points[i].y - m.points[i].y) /
                20;
        }
        error /= eyes;
        sum += error;
        worst = std::max(worst, error);
    }
    const double mean = sum / std::max(found, 1);
    std::cout << "mouth landmark error on " << found << " of " << marked.size()
              << " marked faces: mean " << mean << ", worst " << worst
              << " inter-ocular distances\n";
    RecordProperty("mouth_error_mean", std::to_string(mean));
    EXPECT_LT(mean, 0.05);
    EXPECT_LT(worst, 0.15);
}

// Landmarks placed by hand: a symmetric face, the same turned (nose moved towards one side) and
// tilted (every point rotated about the face's centre).
TEST(FacePose, FromTheEyeLineAndTheNosesPlaceBetweenTheJawsSides) {
    FaceLandmarks face;
    for (size_t i = 36; i < 42; ++i) {
        face.points[i] = {60, 100};
    }
    for (size_t i = 42; i < 48; ++i) {
        face.points[i] = {140, 100};
    }
    face.points[0] = {0, 110};
    face.points[16] = {200, 110};
    face.points[30] = {100, 150};
    EXPECT_NEAR(estimatePose(face).yawDegrees, 0, 1e-9);
    EXPECT_NEAR(estimatePose(face).rollDegrees, 0, 1e-9);
    EXPECT_TRUE(estimatePose(face).frontal());
    FaceLandmarks turned = face;
    turned.points[30].x = 150;  // (150 - 50) / 200 = 0.5: asin 30°
    EXPECT_NEAR(estimatePose(turned).yawDegrees, 30, 1e-6);
    EXPECT_FALSE(estimatePose(turned).frontal());
    FaceLandmarks tilted = face;
    const double a = 15 * 3.14159265358979 / 180;
    for (auto& p : tilted.points) {
        const double x = p.x - 100;
        const double y = p.y - 120;
        p = {100 + x * std::cos(a) - y * std::sin(a), 120 + x * std::sin(a) + y * std::cos(a)};
    }
    EXPECT_NEAR(estimatePose(tilted).rollDegrees, 15, 1e-6);
    EXPECT_NEAR(estimatePose(tilted).yawDegrees, 0, 1e-6) << "a tilt is not a turn";
}

// On a real frontal portrait, turned on the photo by 20°: frontal, then not.
TEST(FacePose, APortraitTiltedOnThePhotoIsNotFrontal) {
    const auto file = test::testFace("luciano.png");
    if (!std::filesystem::exists(kDefaultModel)) {
        GTEST_SKIP() << "needs " << kDefaultModel << " (Debian: libdlib-data)";
    }
    const synth::RgbaImage photo = ui::loadPhoto(file).image;
    const auto upright = detector().detect(photo);
    ASSERT_EQ(upright.size(), 1u);
    const FacePose straight = estimatePose(upright[0]);
    EXPECT_TRUE(straight.frontal()) << straight.yawDegrees << " " << straight.rollDegrees;
    EXPECT_LT(std::abs(straight.rollDegrees), 5);
    // the photo turned 20° clockwise about its centre (nearest pixel)
    synth::RgbaImage rotated(photo.width, photo.height);
    const double a = 20 * 3.14159265358979 / 180;
    const double cx = photo.width / 2.0;
    const double cy = photo.height / 2.0;
    for (int y = 0; y < photo.height; ++y) {
        for (int x = 0; x < photo.width; ++x) {
            const double sx = cx + (x - cx) * std::cos(a) + (y - cy) * std::sin(a);
            const double sy = cy - (x - cx) * std::sin(a) + (y - cy) * std::cos(a);
            const int ix = static_cast<int>(std::lround(sx));
            const int iy = static_cast<int>(std::lround(sy));
            if (ix >= 0 && iy >= 0 && ix < photo.width && iy < photo.height) {
                std::memcpy(rotated.at(x, y), photo.at(ix, iy), 4);
            }
        }
    }
    const auto turned = detector().detect(rotated);
    ASSERT_EQ(turned.size(), 1u);
    const FacePose tilted = estimatePose(turned[0]);
    EXPECT_NEAR(tilted.rollDegrees - straight.rollDegrees, 20, 3);
    EXPECT_FALSE(tilted.frontal());
}

TEST(Landmarks, APictureWithoutAFaceHasNone) {
    if (!std::filesystem::exists(kDefaultModel)) {
        GTEST_SKIP() << "needs " << kDefaultModel << " (libdlib-data)";
    }
    synth::RgbaImage wall(640, 480);
    for (int y = 0; y < 480; ++y) {
        for (int x = 0; x < 640; ++x) {
            uint8_t* p = wall.at(x, y);
            p[0] = static_cast<uint8_t>(x / 3), p[1] = static_cast<uint8_t>(y / 2), p[2] = 90;
            p[3] = 255;
        }
    }
    EXPECT_TRUE(detector().detect(wall).empty());
    EXPECT_TRUE(detector().detect(synth::RgbaImage(8, 8)).empty());
}

TEST(Landmarks, AMissingOrWrongModelIsNamed) {
    try {
        LandmarkDetector d("/nonexistent/model.dat");
        FAIL();
    } catch (const core::InputError& e) {
        EXPECT_THAT(e.what(), HasSubstr("/nonexistent/model.dat"));
        EXPECT_THAT(e.what(), HasSubstr("libdlib-data"));
    }
    EXPECT_THROW(LandmarkDetector(std::string(ROSTO_SOURCE_CONFIG_DIR) + "/scripts/banco.yaml"),
                 core::InputError)
        << "a YAML file is not a model";
}

}  // namespace
}  // namespace rosto::photo_builder
