// A session in which nothing moves is refused: the same picture given for every photo, some
// visemes given the base face's photo, articulations that must differ and do not.

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <iostream>

#include "build_fixture.hpp"

namespace rosto::photo_builder {
namespace {

using ::testing::HasSubstr;
using ::testing::Not;

// A camera that stored one frame 35 times: one error for the session, no presenter.
TEST_F(BuildBase, ThirtyFiveIdenticalPhotosAreNotAPresenter) {
    test::writeSession(face->image, face->points, presenterShapes(), tables, photos,
                       [&](synth::VisemeId, synth::RgbaImage& photo) { photo = face->image; });
    const BuildResult result =
        buildBase(readSession(photos, tables), options(), detector(), tables);
    const std::string report = reportText(result.report);
    std::cout << report;
    EXPECT_TRUE(result.report.failed());
    EXPECT_TRUE(result.base.mouths.empty());
    EXPECT_THAT(report, HasSubstr("ERROR  nothing moves in this session: 33 of 33 "
                                  "viseme photos show the base face's mouth"));
    EXPECT_THAT(report, HasSubstr("02 <p1>, 03 <p2>"));
    EXPECT_THAT(report, Not(HasSubstr("01 <#>,"))) << "the rest viseme may be the base face";
}

// Five visemes given the base face's photo: each named, the others built as they were.
TEST_F(BuildBase, VisemesGivenTheBasePhotoAreNamed) {
    const std::set<int> swapped = {7, 11, 20, 26, 33};  // t2 l2 k2 a ɔ: open mouths
    test::writeSession(face->image, face->points, presenterShapes(), tables, photos,
                       [&](synth::VisemeId v, synth::RgbaImage& photo) {
                           if (swapped.count(tables.visemes()[v].index)) {
                               photo = face->image;
                           }
                       });
    const BuildResult result =
        buildBase(readSession(photos, tables), options(), detector(), tables);
    const std::string errors = findings(result.report, Severity::Error);
    std::cout << errors;
    EXPECT_TRUE(result.report.failed());
    for (const char* file : {"07.png", "11.png", "20.png", "26.png", "33.png"}) {
        EXPECT_THAT(errors, HasSubstr(std::string(file) +
                                      ": the same picture as the base face's (base.png) in the "
                                      "mouth: this viseme's photo must be a shot of its own"));
    }
    EXPECT_EQ(result.report.count(Severity::Error), 5) << errors;
}

// A person who held [p1] for [a] and [i1] for [u]: different shots, the articulation not made.
TEST_F(BuildBase, ArticulationsThatMustDifferAndDoNotAreNamed) {
    const auto p1 = *tables.findViseme("p1"), i1 = *tables.findViseme("i1");
    const auto a = *tables.findViseme("a"), u = *tables.findViseme("u");
    test::writeSession(face->image, face->points, presenterShapes(), tables, photos,
                       [&](synth::VisemeId v, synth::RgbaImage& photo) {
                           if (v == a || v == u) {
                               photo =
                                   test::withMouthOf(face->image, face->points, presenterShapes(),
                                                     v == a ? p1 : i1, tables.restViseme());
                           }
                       });
    const BuildResult result =
        buildBase(readSession(photos, tables), options(), detector(), tables);
    const std::string errors = findings(result.report, Severity::Error);
    std::cout << errors;
    EXPECT_THAT(errors, HasSubstr("26.png: <a> opens the mouth no further than <p1>"));
    EXPECT_THAT(errors, HasSubstr("27.png: <u> is not narrower than <i1>"));
    EXPECT_EQ(result.report.count(Severity::Error), 2) << errors;
}

}  // namespace
}  // namespace rosto::photo_builder
