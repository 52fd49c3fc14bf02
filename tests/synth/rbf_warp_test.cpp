#include "rosto/synth/rbf_warp.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace rosto::synth {
namespace {

// Mouth-like anchor sets: P1..P5, plus variants with more anchors.
const std::vector<Point2> kMouth = {{160, 96}, {160, 140}, {100, 118}, {220, 118}, {160, 240}};
const std::vector<Point2> kOpen = {{158, 80}, {162, 170}, {108, 124}, {212, 121}, {161, 262}};

TEST(RbfWarp, MapsEveryAnchorOntoItsTarget) {
    for (const auto& [from, to] : {std::pair{kMouth, kOpen}, std::pair{kOpen, kMouth}}) {
        const auto warp = RbfWarp::fit(from, to);
        ASSERT_TRUE(warp.has_value());
        for (size_t i = 0; i < from.size(); ++i) {
            const Point2 q = (*warp)(from[i]);
            EXPECT_NEAR(q.x, to[i].x, 1e-4);
            EXPECT_NEAR(q.y, to[i].y, 1e-4);
        }
    }
}

TEST(RbfWarp, WorksForThreeAndForMoreThanFiveAnchors) {
    const std::vector<Point2> three = {{0, 0}, {10, 0}, {0, 10}};
    const std::vector<Point2> threeTo = {{1, 2}, {12, 1}, {-1, 13}};
    std::vector<Point2> eight = kMouth;
    eight.insert(eight.end(), {{130, 100}, {190, 100}, {160, 200}});
    std::vector<Point2> eightTo = kOpen;
    eightTo.insert(eightTo.end(), {{128, 95}, {195, 104}, {160, 215}});
    for (const auto& [from, to] : {std::pair{three, threeTo}, std::pair{eight, eightTo}}) {
        const auto warp = RbfWarp::fit(from, to);
        ASSERT_TRUE(warp.has_value()) << from.size();
        for (size_t i = 0; i < from.size(); ++i) {
            EXPECT_NEAR((*warp)(from[i]).x, to[i].x, 1e-4);
            EXPECT_NEAR((*warp)(from[i]).y, to[i].y, 1e-4);
        }
    }
}

TEST(RbfWarp, IsTheIdentityWhenSourceEqualsTarget) {
    const auto warp = RbfWarp::fit(kMouth, kMouth);
    ASSERT_TRUE(warp.has_value());
    for (double y = -50; y <= 350; y += 13.7) {
        for (double x = -40; x <= 360; x += 11.3) {
            const Point2 q = (*warp)({x, y});
            EXPECT_NEAR(q.x, x, 1e-9);
            EXPECT_NEAR(q.y, y, 1e-9);
        }
    }
}

TEST(RbfWarp, AffineChangeOfAllAnchorsGivesThatAffineMapEverywhere) {
    // rotation by 10°, scale 1.2, shear, translation
    const auto affine = [](Point2 p) {
        const double c = std::cos(0.1745) * 1.2;
        const double s = std::sin(0.1745) * 1.2;
        return Point2{c * p.x - s * p.y + 0.1 * p.y + 17, s * p.x + c * p.y - 9};
    };
    std::vector<Point2> to;
    for (const auto& p : kMouth) {
        to.push_back(affine(p));
    }
    const auto warp = RbfWarp::fit(kMouth, to);
    ASSERT_TRUE(warp.has_value());
    for (double y = 0; y <= 280; y += 7) {
        for (double x = 0; x <= 320; x += 9) {
            const Point2 q = (*warp)({x, y});
            const Point2 e = affine({x, y});
            EXPECT_NEAR(q.x, e.x, 1e-6);
            EXPECT_NEAR(q.y, e.y, 1e-6);
        }
    }
}

// Registration fits through detected landmarks, which are noisy: with smoothing the warp stops
// passing through every point and, for points that differ from an affine map only by noise, stays
// close to that map; without it, it passes exactly through the noise.
TEST(RbfWarp, SmoothingTradesExactnessForFollowingTheAffineTrend) {
    const auto shift = [](Point2 p) { return Point2{p.x * 0.9 + 12, p.y * 0.9 - 5}; };
    std::vector<Point2> from = kMouth;
    from.insert(from.end(), {{130, 100}, {190, 100}, {160, 200}, {120, 180}, {200, 182}});
    std::vector<Point2> to;
    for (size_t i = 0; i < from.size(); ++i) {
        const double noise = (i % 2 == 0 ? 1.5 : -1.5);  // ±1.5 px, alternating
        to.push_back({shift(from[i]).x + noise, shift(from[i]).y - noise});
    }
    const auto exact = RbfWarp::fit(from, to);
    const auto smooth = RbfWarp::fit(from, to, 1e6);
    ASSERT_TRUE(exact && smooth);
    double exactOffTrend = 0;
    double smoothOffTrend = 0;
    for (const auto& p : from) {
        const Point2 e = shift(p);
        exactOffTrend =
            std::max(exactOffTrend, std::hypot((*exact)(p).x - e.x, (*exact)(p).y - e.y));
        smoothOffTrend =
            std::max(smoothOffTrend, std::hypot((*smooth)(p).x - e.x, (*smooth)(p).y - e.y));
    }
    EXPECT_NEAR(exactOffTrend, std::hypot(1.5, 1.5), 1e-3);
    EXPECT_LT(smoothOffTrend, 0.75 * exactOffTrend);
    // Points that do follow an affine map keep it exactly, smoothing or not.
    std::vector<Point2> clean;
    for (const auto& p : from) {
        clean.push_back(shift(p));
    }
    const auto smoothClean = RbfWarp::fit(from, clean, 1e6);
    ASSERT_TRUE(smoothClean);
    for (double y = 0; y <= 280; y += 20) {
        for (double x = 0; x <= 320; x += 20) {
            EXPECT_NEAR((*smoothClean)({x, y}).x, shift({x, y}).x, 1e-6);
            EXPECT_NEAR((*smoothClean)({x, y}).y, shift({x, y}).y, 1e-6);
        }
    }
    EXPECT_FALSE(RbfWarp::fit(from, to, -1).has_value());
}

// The grid rows of the renderer are evaluated vectorised: the same values as at(), point by point,
// on every instruction-set path, for both warps of a set.
TEST(RbfWarpSet, EvaluateRowGivesWhatAtGivesOnEveryPath) {
    const auto set = RbfWarpSet::fit(kMouth, {&kOpen, &kMouth});
    ASSERT_TRUE(set.has_value());
    for (const Simd simd : {Simd::Scalar, Simd::Sse2, Simd::Avx2}) {
        if (!simdSupported(simd)) {
            continue;
        }
        for (const double y : {-20.0, 0.0, 117.5, 300.0}) {
            const int count = 37;
            std::vector<double> x0(count), y0(count), x1(count), y1(count);
            double* xs[] = {x0.data(), x1.data()};
            double* ys[] = {y0.data(), y1.data()};
            set->evaluateRow(-11.0, 8.0, y, count, xs, ys, simd);
            for (int i = 0; i < count; ++i) {
                const Point2 p{-11.0 + i * 8.0, y};
                const Point2 a = set->at(0, p);
                const Point2 b = set->at(1, p);
                EXPECT_EQ(x0[i], a.x) << i;
                EXPECT_EQ(y0[i], a.y) << i;
                EXPECT_EQ(x1[i], b.x) << i;
                EXPECT_EQ(y1[i], b.y) << i;
            }
        }
    }
}

// Kernel values a caller kept (kernelRow) stand in for computing them: the same values bit for
// bit, on every path; and they are what is used (a planted row changes the result).
TEST(RbfWarpSet, KeptKernelRowsGiveTheSameRow) {
    const auto set = RbfWarpSet::fit(kMouth, {&kOpen, &kMouth});
    ASSERT_TRUE(set.has_value());
    ASSERT_EQ(set->centreCount(), kMouth.size());
    const int count = 29;
    for (const Simd simd : {Simd::Scalar, Simd::Sse2, Simd::Avx2}) {
        if (!simdSupported(simd)) {
            continue;
        }
        const double y = 117.0;
        std::vector<std::vector<double>> rows(set->centreCount(), std::vector<double>(count));
        std::vector<const double*> kept(set->centreCount(), nullptr);
        for (size_t j = 0; j < set->centreCount(); j += 2) {  // every other centre kept
            set->kernelRow(j, -16.0, 8.0, y, count, rows[j].data(), simd);
            kept[j] = rows[j].data();
        }
        std::vector<double> u0(count), v0(count), u1(count), v1(count);
        std::vector<double> ku0(count), kv0(count), ku1(count), kv1(count);
        double* us[] = {u0.data(), u1.data()};
        double* vs[] = {v0.data(), v1.data()};
        double* kus[] = {ku0.data(), ku1.data()};
        double* kvs[] = {kv0.data(), kv1.data()};
        set->evaluateRow(-16.0, 8.0, y, count, us, vs, simd);
        set->evaluateRow(-16.0, 8.0, y, count, kus, kvs, simd, kept.data());
        EXPECT_EQ(u0, ku0);
        EXPECT_EQ(v0, kv0);
        EXPECT_EQ(u1, ku1);
        EXPECT_EQ(v1, kv1);
        rows[0][3] += 1;
        set->evaluateRow(-16.0, 8.0, y, count, kus, kvs, simd, kept.data());
        EXPECT_NE(ku0[3], u0[3]) << "the kept row is not used";
        EXPECT_EQ(ku0[4], u0[4]);
    }
}

// The elimination is vectorised per instruction set; the warp must not depend on which.
TEST(RbfWarpSet, FitGivesTheSameWarpOnEveryPath) {
    // sixty anchors, as many as a detailed base carries, on a wobbly ring and its inside
    std::vector<Point2> from;
    std::vector<Point2> to;
    for (int i = 0; i < 60; ++i) {
        const double t = i * 0.61;
        const double radius = 40 + 25 * std::sin(i * 1.7) + (i % 3) * 9;
        from.push_back({130 + radius * std::cos(t), 120 + radius * std::sin(t)});
        to.push_back(
            {from.back().x + 3 * std::sin(i * 0.9), from.back().y + 5 * std::cos(i * 1.3)});
    }
    const auto scalar = RbfWarpSet::fit(from, {&to, &from}, 0, Simd::Scalar);
    ASSERT_TRUE(scalar.has_value());
    int compared = 0;
    for (const Simd simd : {Simd::Sse2, Simd::Avx2}) {
        if (!simdSupported(simd)) {
            continue;
        }
        const auto other = RbfWarpSet::fit(from, {&to, &from}, 0, simd);
        ASSERT_TRUE(other.has_value()) << simdName(simd);
        for (int y = 0; y <= 260; y += 13) {
            for (int x = 0; x <= 260; x += 13) {
                const Point2 p{static_cast<double>(x), static_cast<double>(y)};
                for (size_t k = 0; k < 2; ++k) {
                    EXPECT_EQ(other->at(k, p).x, scalar->at(k, p).x) << simdName(simd);
                    EXPECT_EQ(other->at(k, p).y, scalar->at(k, p).y) << simdName(simd);
                }
            }
        }
        ++compared;
    }
    if (compared == 0) {
        GTEST_SKIP() << "only the scalar path is built here: nothing to compare it with";
    }
}

// The right-hand sides of a set are solved side by side in one padded block: each warp of a set
// of one, two or three is the warp fitted to its target alone, bit for bit, and maps every anchor
// onto that target, for anchor counts on and off the block's multiples of four, on every path.
TEST(RbfWarpSet, EachWarpOfASetIsItsTargetsOwnFit) {
    for (const size_t n : {3u, 5u, 8u, 13u, 38u, 61u}) {
        std::vector<Point2> from;
        std::vector<std::vector<Point2>> targets(3);
        for (size_t i = 0; i < n; ++i) {
            const double t = static_cast<double>(i) * 0.83;
            const double radius = 30 + 20 * std::sin(static_cast<double>(i) * 2.3);
            from.push_back({150 + radius * std::cos(t), 110 + radius * std::sin(t)});
            for (size_t k = 0; k < targets.size(); ++k) {
                const double wobble =
                    static_cast<double>(k + 1) *
                    std::sin(static_cast<double>(i) * 1.1 + static_cast<double>(k));
                targets[k].push_back({from.back().x + wobble, from.back().y - 2 * wobble});
            }
        }
        for (const Simd simd : {Simd::Scalar, Simd::Sse2, Simd::Avx2}) {
            if (!simdSupported(simd)) {
                continue;
            }
            for (size_t count = 1; count <= targets.size(); ++count) {
                std::vector<const std::vector<Point2>*> of;
                for (size_t k = 0; k < count; ++k) {
                    of.push_back(&targets[k]);
                }
                const auto set = RbfWarpSet::fit(from, of, 0, simd);
                ASSERT_TRUE(set.has_value()) << n << " anchors, " << count << " targets";
                ASSERT_EQ(set->size(), count);
                for (size_t k = 0; k < count; ++k) {
                    const auto alone = RbfWarpSet::fit(from, {&targets[k]}, 0, simd);
                    ASSERT_TRUE(alone.has_value());
                    for (size_t i = 0; i < n; ++i) {
                        const Point2 p = set->at(k, from[i]);
                        EXPECT_NEAR(p.x, targets[k][i].x, 1e-6) << n << " anchors, warp " << k;
                        EXPECT_NEAR(p.y, targets[k][i].y, 1e-6) << n << " anchors, warp " << k;
                        const Point2 between{from[i].x + 3.5, from[i].y - 1.25};
                        EXPECT_EQ(p.x, alone->at(0, from[i]).x);
                        EXPECT_EQ(set->at(k, between).y, alone->at(0, between).y);
                    }
                }
            }
        }
    }
}

TEST(RbfWarp, RejectsDegenerateAnchors) {
    EXPECT_FALSE(RbfWarp::fit({{0, 0}, {0, 0}, {5, 5}}, {{0, 0}, {1, 1}, {5, 5}}).has_value());
    EXPECT_FALSE(RbfWarp::fit({{0, 0}, {1, 1}, {2, 2}, {3, 3}}, {{0, 0}, {1, 1}, {2, 2}, {3, 3}})
                     .has_value());
    EXPECT_FALSE(RbfWarp::fit({{0, 0}, {1, 0}}, {{0, 0}, {1, 0}}).has_value());
    EXPECT_FALSE(RbfWarp::fit(kMouth, {{0, 0}}).has_value());
    // an anchor that is not a number, or not finite, first, in the middle or last
    for (const double bad :
         {std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::infinity()}) {
        for (const size_t at : {size_t{0}, size_t{2}, kMouth.size() - 1}) {
            std::vector<Point2> from = kMouth;
            from[at].y = bad;
            for (const Simd simd : {Simd::Scalar, Simd::Sse2, Simd::Avx2}) {
                if (simdSupported(simd)) {
                    EXPECT_FALSE(RbfWarpSet::fit(from, {&kOpen}, 0, simd).has_value())
                        << bad << " at " << at << ", " << simdName(simd);
                }
            }
        }
    }
}

TEST(KeptApart, PointsThatMeetAreSpreadAboutTheirMiddleAndOthersLeftAsTheyAre) {
    const auto [a, b] = keptApart({10, 50.5}, {12, 50.5}, 2.0);
    EXPECT_EQ(a.x, 10);
    EXPECT_EQ(b.x, 12);
    EXPECT_DOUBLE_EQ(a.y, 49.5);
    EXPECT_DOUBLE_EQ(b.y, 51.5);
    const auto [c, d] = keptApart({10, 40}, {10, 45}, 2.0);  // already 5 px apart
    EXPECT_DOUBLE_EQ(c.y, 40);
    EXPECT_DOUBLE_EQ(d.y, 45);
    // and with them the warp can be fitted where one place for both could not
    const std::vector<Point2> from = {{0, 0}, {100, 0}, {0, 100}, {100, 100}, a, b};
    EXPECT_TRUE(RbfWarp::fit(from, from).has_value());
    EXPECT_FALSE(
        RbfWarp::fit({{0, 0}, {100, 0}, {0, 100}, {100, 100}, {11, 50.5}, {11, 50.5}}, from)
            .has_value());
}

}  // namespace
}  // namespace rosto::synth
