// Video export, checked with libavformat/libavcodec reading the file back.

#include "rosto/video_export/video_export.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libswscale/swscale.h>
}

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <fstream>
#include <iostream>
#include <sstream>
#include <tuple>

#include "rosto/espeak/espeak_speech.hpp"
#include "rosto/synth/expression.hpp"
#include "rosto/synth/head_motion.hpp"
#include "rosto/synth/image_base.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/synth/resample.hpp"
#include "rosto/tts_bridge/recorded_speech.hpp"
#include "rosto/tts_bridge/wav.hpp"
#include "support/speech.hpp"
#include "support/temp_dir.hpp"

namespace rosto::video_export {
namespace {

using ::testing::HasSubstr;

struct Probe {
    std::string videoCodec, audioCodec;
    int width = 0, height = 0, pixelFormat = -1, sampleRate = 0;
    long videoPackets = 0;
    double videoSeconds = 0, audioSeconds = 0;
    bool moovBeforeMdat = false;
    int64_t audioBitRate = 0;
    double worstInterleaveSeconds = 0;  // how far one stream's packets run ahead of the other's
    synth::RgbaImage firstFrame;
    synth::RgbaImage laterFrame;  // the picture shown `later` frames after the first
};

synth::RgbaImage toRgba(const AVFrame* frame) {
    synth::RgbaImage out(frame->width, frame->height);
    SwsContext* s = sws_getContext(
        frame->width, frame->height, static_cast<AVPixelFormat>(frame->format), frame->width,
        frame->height, AV_PIX_FMT_RGBA, SWS_BICUBIC, nullptr, nullptr, nullptr);
    // libswscale may write past a row's end: an aligned, padded buffer, then copy
    const int strideBytes = (frame->width * 4 + 63) / 64 * 64;
    std::vector<uint8_t> rgba(static_cast<size_t>(strideBytes) * frame->height + 64);
    uint8_t* dst[] = {rgba.data()};
    const int stride[] = {strideBytes};
    sws_scale(s, frame->data, frame->linesize, 0, frame->height, dst, stride);
    sws_freeContext(s);
    for (int y = 0; y < frame->height; ++y) {
        std::memcpy(out.at(0, y), &rgba[static_cast<size_t>(y) * strideBytes],
                    static_cast<size_t>(frame->width) * 4);
    }
    return out;
}

Probe probe(const std::filesystem::path& file, long later = 0) {
    Probe p;
    AVFormatContext* f = nullptr;
    EXPECT_EQ(avformat_open_input(&f, file.c_str(), nullptr, nullptr), 0);
    EXPECT_GE(avformat_find_stream_info(f, nullptr), 0);
    int videoIndex = -1;
    AVCodecContext* decoder = nullptr;
    for (unsigned i = 0; i < f->nb_streams; ++i) {
        const AVCodecParameters* c = f->streams[i]->codecpar;
        if (c->codec_type == AVMEDIA_TYPE_VIDEO) {
            videoIndex = static_cast<int>(i);
            p.videoCodec = avcodec_get_name(c->codec_id);
            p.width = c->width;
            p.height = c->height;
            p.pixelFormat = c->format;
            const AVCodec* codec = avcodec_find_decoder(c->codec_id);
            decoder = avcodec_alloc_context3(codec);
            avcodec_parameters_to_context(decoder, c);
            avcodec_open2(decoder, codec, nullptr);
        } else if (c->codec_type == AVMEDIA_TYPE_AUDIO) {
            p.audioCodec = avcodec_get_name(c->codec_id);
            p.sampleRate = c->sample_rate;
            p.audioBitRate = c->bit_rate;
            p.audioSeconds =
                static_cast<double>(f->streams[i]->duration) * av_q2d(f->streams[i]->time_base);
        }
    }
    AVPacket* packet = av_packet_alloc();
    AVFrame* frame = av_frame_alloc();
    int64_t lastEnd = 0;
    long shown = 0;
    double lastVideoS = -1, lastAudioS = -1;
    while (av_read_frame(f, packet) >= 0) {
        const double at =
            static_cast<double>(packet->dts) * av_q2d(f->streams[packet->stream_index]->time_base);
        (packet->stream_index == videoIndex ? lastVideoS : lastAudioS) = at;
        if (lastVideoS >= 0 && lastAudioS >= 0) {
            p.worstInterleaveSeconds =
                std::max(p.worstInterleaveSeconds, std::abs(lastVideoS - lastAudioS));
        }
        if (packet->stream_index == videoIndex) {
            ++p.videoPackets;
            lastEnd = std::max(lastEnd, packet->pts + packet->duration);
            // every packet decoded, the pictures counted in display order
            if (avcodec_send_packet(decoder, packet) >= 0) {
                while (avcodec_receive_frame(decoder, frame) == 0) {
                    if (shown == 0) {
                        p.firstFrame = toRgba(frame);
                    }
                    if (shown == later) {
                        p.laterFrame = toRgba(frame);
                    }
                    ++shown;
                }
            }
        }
        av_packet_unref(packet);
    }
    if (videoIndex >= 0) {
        p.videoSeconds = static_cast<double>(lastEnd) * av_q2d(f->streams[videoIndex]->time_base);
    }
    av_frame_free(&frame);
    av_packet_free(&packet);
    avcodec_free_context(&decoder);
    avformat_close_input(&f);
    std::ifstream in(file, std::ios::binary);
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    p.moovBeforeMdat = bytes.find("moov") < bytes.find("mdat");
    return p;
}

// The largest mean difference over the 8x8 blocks of the w x h region: a part of the picture put
// in the wrong place shows in some block even where the mean over the region stays small.
double worstBlockDifference(const synth::RgbaImage& a, int ax, int ay, const synth::RgbaImage& b,
                            int w, int h) {
    double worst = 0;
    for (int by = 0; by + 8 <= h; by += 8) {
        for (int bx = 0; bx + 8 <= w; bx += 8) {
            double sum = 0;
            for (int y = by; y < by + 8; ++y) {
                for (int x = bx; x < bx + 8; ++x) {
                    for (int c = 0; c < 3; ++c) {
                        sum += std::abs(int(a.at(ax + x, ay + y)[c]) - int(b.at(x, y)[c]));
                    }
                }
            }
            worst = std::max(worst, sum / (8 * 8 * 3));
        }
    }
    return worst;
}

const synth::PhoneticTables& tables() {
    static const synth::PhoneticTables t = synth::PhoneticTables::load(
        std::string(ROSTO_SOURCE_CONFIG_DIR) + "/phonetics/pt-br.visemes");
    return t;
}

double meanDifference(const synth::RgbaImage& a, int ax, int ay, const synth::RgbaImage& b, int w,
                      int h) {
    double sum = 0;
    for (int y = 0; y < h; ++y) {
        for (int x = 0; x < w; ++x) {
            for (int c = 0; c < 3; ++c) {
                sum += std::abs(int(a.at(ax + x, ay + y)[c]) - int(b.at(x, y)[c]));
            }
        }
    }
    return sum / (w * h * 3.0);
}

// "Bom dia, em que posso ajudar?" with the built-in presenter, exported at 30 fps, the head
// still unless `headMotion` is given.
struct Greeting {
    synth::Utterance u = test::speech().speak("Bom dia, em que posso ajudar?");
    synth::ImageBase base = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
    synth::VisemeTrack track = synth::buildVisemeTrack(u.phones, tables());
    ExportReport exportTo(const std::filesystem::path& mp4, double headMotion = 0) const {
        ExportOptions options;
        options.fps = 30;
        options.headMotion = headMotion;
        return exportVideo(u, track, base, mp4, options);
    }
};

// The worst column's mean difference between a decoded frame and the expected picture, and
// which column it is.
std::pair<double, int> worstColumn(const synth::RgbaImage& video, const synth::RgbaImage& expected,
                                   int rows) {
    double worst = 0;
    int column = -1;
    for (int x = 0; x < expected.width; ++x) {
        double sum = 0;
        for (int y = 0; y < rows; ++y) {
            for (int c = 0; c < 3; ++c) {
                sum += std::abs(int(video.at(x, y)[c]) - int(expected.at(x, y)[c]));
            }
        }
        const double mean = sum / (rows * 3.0);
        if (mean > worst) {
            worst = mean;
            column = x;
        }
    }
    return {worst, column};
}

TEST(VideoExport, ShortSentenceHasTheRightStreamsDurationsAndFrames) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "bom-dia.mp4";
    const Greeting g;
    const synth::ImageBase& base = g.base;
    const synth::VisemeTrack& track = g.track;
    const ExportReport r = g.exportTo(mp4);
    // the frame whose mouth is farthest from the rest pose, as the renderer draws it
    synth::Renderer renderer(base);
    const synth::RgbaImage& rest = base.mouths[tables().restViseme()].image;
    long later = 0;
    double farthest = 0;
    synth::RgbaImage expected;
    synth::RgbaImage frame;
    for (long i = 0; i < r.frames; ++i) {
        renderer.renderFrame(synth::poseAt(track, base, static_cast<double>(i) * 1000 / 30), frame);
        const double d = meanDifference(frame, base.cropX, base.cropY, rest, base.cropWidth(),
                                        base.cropHeight());
        if (d > farthest) {
            farthest = d;
            later = i;
            expected =
                synth::cropOf(frame, base.cropX, base.cropY, base.cropWidth(), base.cropHeight());
        }
    }
    const Probe p = probe(mp4, later);
    EXPECT_EQ(p.videoCodec, "h264");
    EXPECT_EQ(p.pixelFormat, AV_PIX_FMT_YUV420P);
    EXPECT_EQ(p.width, 600);
    EXPECT_EQ(p.height, 800);
    EXPECT_EQ(p.audioCodec, "aac");
    EXPECT_GE(p.audioBitRate, 64000) << "speech stays intelligible";
    // the muxer gets both streams as they are made: no more than a frame or so apart in the file
    std::cout << "utterance export: streams interleaved within " << p.worstInterleaveSeconds
              << " s\n";
    EXPECT_LT(p.worstInterleaveSeconds, 0.25);
    EXPECT_EQ(p.sampleRate, 22050);
    EXPECT_TRUE(p.moovBeforeMdat) << "not faststart";
    EXPECT_NEAR(p.videoSeconds, p.audioSeconds, 1.0 / 30 + 1e-3);  // within one frame
    EXPECT_EQ(p.videoPackets, static_cast<long>(std::ceil(p.videoSeconds * 30 - 1e-6)));
    EXPECT_EQ(r.frames, p.videoPackets);
    EXPECT_FALSE(std::filesystem::exists(dir.path() / "bom-dia.mp4.partial.mp4"));
    // the first frame is the rest pose: the built-in presenter's face
    ASSERT_EQ(p.firstFrame.width, 600);
    const double toRest = meanDifference(p.firstFrame, base.cropX, base.cropY,
                                         base.mouths[tables().restViseme()].image, base.cropWidth(),
                                         base.cropHeight());
    const double toA = meanDifference(p.firstFrame, base.cropX, base.cropY,
                                      base.mouths[*tables().findViseme("a")].image,
                                      base.cropWidth(), base.cropHeight());
    EXPECT_LT(toRest, 3.0);  // H.264 at crf 20 stays within a few levels
    EXPECT_LT(toRest, toA / 2);
    // that frame in the video is the renderer's, in the right place: only the mouth region is
    // converted per frame
    ASSERT_EQ(p.laterFrame.width, 600);
    const double toFrame = meanDifference(p.laterFrame, base.cropX, base.cropY, expected,
                                          base.cropWidth(), base.cropHeight());
    const double laterToRest = meanDifference(p.laterFrame, base.cropX, base.cropY, rest,
                                              base.cropWidth(), base.cropHeight());
    const double worst = worstBlockDifference(p.laterFrame, base.cropX, base.cropY, expected,
                                              base.cropWidth(), base.cropHeight());
    // measured: mean 1.8, worst block 8.9 (H.264 at crf 20); with the chroma planes' rows
    // placed as the luma's, the worst block was 18.6
    EXPECT_LT(worst, 13.0);
    EXPECT_LT(toFrame, 3.0);
    EXPECT_LT(toFrame, laterToRest / 2) << "frame " << later << " looks like the rest pose";
}

// Issue 46, point 7: beside the mouth region a grey bar, 16 minus the region's width mod 16
// pixels wide (libswscale writing whole runs past an offset destination's end). Every column
// of a frame is the renderer's, within the codec's error.
TEST(VideoExport, EveryColumnOfAFrameIsTheRenderersFrame) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "colunas.mp4";
    const Greeting g;
    const synth::ImageBase& base = g.base;
    const synth::VisemeTrack& track = g.track;
    const ExportReport r = g.exportTo(mp4);
    const long middle = r.frames / 2;
    synth::Renderer renderer(base);
    synth::RgbaImage expected;
    renderer.renderFrame(synth::poseAt(track, base, static_cast<double>(middle) * 1000 / 30),
                         expected);
    const Probe p = probe(mp4, middle);
    ASSERT_EQ(p.laterFrame.width, expected.width) << "the presenter fills the video at 1:1";
    ASSERT_EQ(p.laterFrame.height, expected.height);
    const auto [worst, worstAt] = worstColumn(p.laterFrame, expected, expected.height);
    std::cout << "utterance export: worst column " << worstAt << ", mean difference " << worst
              << "\n";
    // measured: 20.8 at column 439 with the bar; 3.4 (hair at column 502, the codec) without
    EXPECT_LT(worst, 6.0) << "column " << worstAt << " is not the renderer's";
}

// Issue 47: by default the head moves as synth::HeadMotion says for the utterance, over still
// shoulders: each frame is the renderer's with the head moved, and not the still one.
TEST(VideoExport, TheHeadMovesWithTheSpeechOverStillShoulders) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "cabeca.mp4";
    const Greeting g;
    const ExportReport r = g.exportTo(mp4, 1);
    const long middle = r.frames / 2;
    const double ms = static_cast<double>(middle) * 1000 / 30;
    synth::Renderer renderer(g.base);
    synth::RgbaImage still, moved;
    renderer.renderFrame(synth::poseAt(g.track, g.base, ms), still);
    const synth::HeadFrame head = synth::headFrameOf(g.base);
    const synth::HeadPose pose = synth::HeadMotion::of(g.u).at(ms);
    ASSERT_GT(std::abs(pose.rotationDeg), 0.3) << "a question's last phrase tilts the head";
    synth::moveHead(still, pose, head, moved);
    const Probe p = probe(mp4, middle);
    ASSERT_EQ(p.laterFrame.width, moved.width);
    const int headRows = static_cast<int>(head.neckY - head.band);
    const auto [toMoved, movedAt] = worstColumn(p.laterFrame, moved, headRows);
    const auto [toStill, stillAt] = worstColumn(p.laterFrame, still, headRows);
    std::cout << "moving head: worst column " << movedAt << " " << toMoved
              << " from the moved frame, " << toStill << " from the still one\n";
    EXPECT_LT(toMoved, 6.0) << "column " << movedAt << " is not the moved head's";
    EXPECT_GT(toStill, 2 * toMoved) << "the head did not move";
    // below the neck's band the shoulders are the still frame's
    const int neckEnd = static_cast<int>(std::ceil(head.neckY + head.band)) + 1;
    double sum = 0;
    for (int y = neckEnd; y < still.height; ++y) {
        for (int x = 0; x < still.width; ++x) {
            for (int c = 0; c < 3; ++c) {
                sum += std::abs(int(p.laterFrame.at(x, y)[c]) - int(still.at(x, y)[c]));
            }
        }
    }
    EXPECT_LT(sum / ((still.height - neckEnd) * still.width * 3.0), 2.0);
}

// Issue 47: a video's mood is laid on every frame, about that frame's own mouth.
TEST(VideoExport, AMoodIsLaidOnEveryFrame) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "sorriso.mp4";
    const Greeting g;
    ExportOptions options;
    options.fps = 30;
    options.headMotion = 0;
    options.expression = {1, 0, 0};
    const ExportReport r = exportVideo(g.u, g.track, g.base, mp4, options);
    const long middle = r.frames / 2;
    const synth::Pose pose =
        synth::poseAt(g.track, g.base, static_cast<double>(middle) * 1000 / 30);
    synth::Renderer renderer(g.base);
    synth::RgbaImage neutral, smiling;
    renderer.renderFrame(pose, neutral);
    synth::applyExpression(neutral, options.expression, synth::featuresOf(g.base, pose.anchors),
                           smiling);
    const Probe p = probe(mp4, middle);
    ASSERT_EQ(p.laterFrame.width, smiling.width);
    // the mouth's region, where the smile shows most
    const synth::ImageBase& b = g.base;
    const auto region = [&](const synth::RgbaImage& image) {
        return synth::cropOf(image, b.cropX, b.cropY, b.cropWidth(), b.cropHeight());
    };
    const double toSmile = meanDifference(p.laterFrame, b.cropX, b.cropY, region(smiling),
                                          b.cropWidth(), b.cropHeight());
    const double toNeutral = meanDifference(p.laterFrame, b.cropX, b.cropY, region(neutral),
                                            b.cropWidth(), b.cropHeight());
    std::cout << "smiling export: mouth region " << toSmile << " from the smile, " << toNeutral
              << " from neutral\n";
    EXPECT_LT(toSmile, 3.0);
    EXPECT_GT(toNeutral, 2 * toSmile) << "no smile";
}

TEST(VideoExport, RecordedSpeechAndSizeLetterbox) {
    test::TempDir dir;
    // a "recording": eSpeak's audio written to a WAV, with its phones as a plain phone list
    const synth::Utterance spoken = test::speech().speak("Seu voo sai às nove horas.");
    tts_bridge::writeWav(dir.path() / "rec.wav", spoken.sampleRate, spoken.samples);
    const synth::Utterance u =
        tts_bridge::loadRecordedUtterance(dir.path() / "rec.wav", spoken.phones);
    const auto mp4 = dir.path() / "rec.mp4";
    ExportOptions options;
    options.width = 1280;
    options.height = 720;
    options.headMotion = 0;  // the face where the letterbox's scale puts it
    exportVideo(u, synth::buildVisemeTrack(u.phones, tables()),
                synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables()), mp4, options);
    const Probe p = probe(mp4);
    EXPECT_EQ(p.width, 1280);
    EXPECT_EQ(p.height, 720);
    EXPECT_NEAR(p.audioSeconds, u.audioMs() / 1000, 0.05);
    EXPECT_NEAR(p.videoSeconds, p.audioSeconds, 1.0 / 25 + 1e-3);
    // Letterboxed, not stretched: the 600x800 face scaled by 0.9 to 540x720 in the middle
    // (x 370..909), each bar row the colour of the face's edge in that row, carried outwards.
    const synth::ImageBase base = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
    const synth::RgbaImage& video = p.firstFrame;
    const auto near = [](const uint8_t* a, const uint8_t* b, int tolerance) {
        return std::abs(a[0] - b[0]) <= tolerance && std::abs(a[1] - b[1]) <= tolerance &&
               std::abs(a[2] - b[2]) <= tolerance;
    };
    int unevenRows = 0;
    int offColourRows = 0;
    for (int y = 4; y < 716; y += 8) {
        // far from the face (x < 360, x > 920) the row is one colour
        for (const int x0 : {0, 921}) {
            for (int x = x0; x < x0 + 359; x += 3) {
                if (!near(video.at(x, y), video.at(x0 + 179, y), 6)) {
                    ++unevenRows;
                    break;
                }
            }
        }
        // that of the face's own edge (the backdrop), where the edge above it is backdrop too
        if (y < 300 && !near(video.at(100, y), base.face.at(0, y * 10 / 9), 10)) {
            ++offColourRows;
        }
    }
    EXPECT_EQ(unevenRows, 0);
    EXPECT_EQ(offColourRows, 0);
    // the skin of the cheeks in the row through the mouth, where the scale puts it
    const auto skinSpan = [](const synth::RgbaImage& image, int y) {
        int left = -1;
        int right = -1;
        for (int x = 0; x < image.width; ++x) {
            const uint8_t* px = image.at(x, y);
            if (px[0] > px[2] + 40) {
                left = left < 0 ? x : left;
                right = x;
            }
        }
        return std::pair(left, right);
    };
    const auto [faceLeft, faceRight] = skinSpan(base.face, 600);
    const auto [videoLeft, videoRight] = skinSpan(video, 540);
    ASSERT_GT(faceLeft, 0);
    EXPECT_NEAR(videoLeft, 370 + faceLeft * 0.9, 3);
    EXPECT_NEAR(videoRight, 370 + faceRight * 0.9, 3);
}

// A recording whose sound goes on after its last phone (within the 5 % the timing may miss):
// the video lasts as long as the sound, the face at rest at the end.
// Issue 46, point 7: a photograph's edge has grain; carried out row by row into the letterbox it
// made streaks. The bars are the backdrop blurred: their rows change smoothly.
TEST(VideoExport, TheLetterboxOfAGrainyEdgeHasNoStreaks) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "grao.mp4";
    synth::ImageBase base = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
    std::uint32_t seed = 12345;
    for (int y = 0; y < base.face.height; ++y) {
        for (const int x : {0, 1, 2, 3, base.face.width - 4, base.face.width - 3,
                            base.face.width - 2, base.face.width - 1}) {
            seed = seed * 1664525u + 1013904223u;
            const int grain = static_cast<int>(seed >> 27) - 16;  // -16..15, as a camera's
            for (int c = 0; c < 3; ++c) {
                uint8_t* px = base.face.at(x, y);
                px[c] = static_cast<uint8_t>(std::clamp(px[c] + grain, 0, 255));
            }
        }
    }
    const synth::Utterance u = test::speech().speak("Olá.");
    ExportOptions options;
    options.width = 1280;
    options.height = 720;
    options.headMotion = 0;  // the face where the letterbox's scale puts it
    exportVideo(u, synth::buildVisemeTrack(u.phones, tables()), base, mp4, options);
    const synth::RgbaImage& video = probe(mp4).firstFrame;
    ASSERT_EQ(video.width, 1280);
    // the mean step between neighbouring rows of each bar, away from the shoulders
    double steps = 0;
    int count = 0;
    for (const int x : {100, 1180}) {
        for (int y = 20; y < 560; ++y) {
            for (int c = 0; c < 3; ++c) {
                steps += std::abs(video.at(x, y)[c] - video.at(x, y + 1)[c]);
                ++count;
            }
        }
    }
    const double meanStep = steps / count;
    std::cout << "utterance export: the letterbox's mean step between rows " << meanStep << "\n";
    EXPECT_LT(meanStep, 1.5) << "the edge's grain drawn out into streaks";
}

TEST(VideoExport, TheVideoLastsAsLongAsTheSound) {
    test::TempDir dir;
    synth::Utterance spoken = test::speech().speak("Obrigada, até logo.");
    const double phonesMs = spoken.audioMs();
    spoken.samples.resize(spoken.samples.size() * 104 / 100, 0);  // 4 % of silence after it
    tts_bridge::writeWav(dir.path() / "rec.wav", spoken.sampleRate, spoken.samples);
    const synth::Utterance u =
        tts_bridge::loadRecordedUtterance(dir.path() / "rec.wav", spoken.phones);
    const auto mp4 = dir.path() / "rec.mp4";
    exportVideo(u, synth::buildVisemeTrack(u.phones, tables()),
                synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables()), mp4, {});
    const Probe p = probe(mp4);
    EXPECT_GT(u.audioMs(), phonesMs + 30);
    EXPECT_NEAR(p.audioSeconds, u.audioMs() / 1000, 0.05);
    EXPECT_GE(p.videoSeconds, u.audioMs() / 1000 - 1.0 / 25) << "the picture ends before the sound";
}

// An export that fails half-way (here the progress callback throws, as a full disk would in
// the muxer) leaves neither the video nor a partial file, and an older file of that name as it was.
TEST(VideoExport, AFailureHalfWayLeavesNoFileAndKeepsTheOldOne) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "half.mp4";
    std::ofstream(mp4) << "an older video";
    const synth::Utterance u = test::speech().speak("Bom dia, em que posso ajudar?");
    const synth::ImageBase base = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
    ExportOptions options;
    double reached = 0;
    options.progress = [&](double done) {
        reached = done;
        if (done > 0.5) {
            throw std::runtime_error("disk full");
        }
    };
    EXPECT_THROW(exportVideo(u, synth::buildVisemeTrack(u.phones, tables()), base, mp4, options),
                 std::runtime_error);
    EXPECT_GT(reached, 0.5) << "the failure came half-way, not before the first frame";
    std::vector<std::string> left;
    for (const auto& entry : std::filesystem::directory_iterator(dir.path())) {
        left.push_back(entry.path().filename().string());
    }
    EXPECT_EQ(left, std::vector<std::string>{"half.mp4"}) << "no partial file";
    std::ifstream in(mp4);
    const std::string kept((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    EXPECT_EQ(kept, "an older video");
}

// The WAV writer read back by FFmpeg, not by the project's own reader: what another program sees.
TEST(WavWriter, FfmpegReadsWhatItWrote) {
    test::TempDir dir;
    const auto file = dir.path() / "x.wav";
    const std::vector<int16_t> samples = {0, 1000, -1000, 32767, -32768, 7};
    tts_bridge::writeWav(file, 22050, samples);
    AVFormatContext* f = nullptr;
    ASSERT_EQ(avformat_open_input(&f, file.c_str(), nullptr, nullptr), 0);
    ASSERT_GE(avformat_find_stream_info(f, nullptr), 0);
    ASSERT_EQ(f->nb_streams, 1u);
    const AVCodecParameters* c = f->streams[0]->codecpar;
    EXPECT_EQ(std::string(avcodec_get_name(c->codec_id)), "pcm_s16le");
    EXPECT_EQ(c->sample_rate, 22050);
    EXPECT_EQ(c->ch_layout.nb_channels, 1);
    std::vector<int16_t> read;
    AVPacket* packet = av_packet_alloc();
    while (av_read_frame(f, packet) >= 0) {
        for (int i = 0; i + 1 < packet->size; i += 2) {
            read.push_back(static_cast<int16_t>(packet->data[i] | packet->data[i + 1] << 8));
        }
        av_packet_unref(packet);
    }
    av_packet_free(&packet);
    avformat_close_input(&f);
    EXPECT_EQ(read, samples);
}

// A caller's mistake is refused before any file is made.
TEST(VideoExport, RefusesImpossibleOptionsAndWritesNothing) {
    test::TempDir dir;
    const synth::Utterance u = test::speech().speak("Olá.");
    const auto base = synth::loadImageBase(ROSTO_BUILT_PRESENTER_DIR, tables());
    const auto track = synth::buildVisemeTrack(u.phones, tables());
    for (const auto& [fps, width, height] :
         {std::tuple{0, 0, 0}, std::tuple{25, 8, 720}, std::tuple{25, 1280, 99999}}) {
        ExportOptions options;
        options.fps = fps;
        options.width = width;
        options.height = height;
        EXPECT_THROW(exportVideo(u, track, base, dir.path() / "x.mp4", options),
                     std::invalid_argument);
    }
    EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

// The kiosk's --record: frames and sound as they come, in one MP4 of the screen's aspect.
TEST(ScreenRecorder, WritesTheFramesAndSoundItIsGiven) {
    test::TempDir dir;
    const auto mp4 = dir.path() / "session.mp4";
    {
        ScreenRecorder recorder(mp4, 320, 240, 22050);
        std::vector<uint8_t> screen(320 * 240 * 4);
        std::vector<int16_t> sound(22050 / 25);
        for (int i = 0; i < 50; ++i) {  // two seconds
            for (size_t p = 0; p < screen.size(); p += 4) {
                screen[p] = 200, screen[p + 1] = static_cast<uint8_t>(i * 4), screen[p + 2] = 40;
                screen[p + 3] = 255;
            }
            recorder.addFrame(screen.data(), 320 * 4);
            for (size_t k = 0; k < sound.size(); ++k) {
                sound[k] = static_cast<int16_t>(6000 * std::sin(static_cast<double>(k) * 0.12));
            }
            recorder.addAudio(sound.data(), sound.size());
        }
        EXPECT_FALSE(std::filesystem::exists(mp4)) << "in place only when finished";
        const ExportReport report = recorder.finish();
        EXPECT_EQ(report.frames, 50);
        EXPECT_NEAR(report.audioMs, 2000, 1);
    }
    const Probe p = probe(mp4);
    EXPECT_EQ(p.videoCodec, "h264");
    EXPECT_EQ(p.audioCodec, "aac");
    EXPECT_EQ(p.width, 320);
    EXPECT_EQ(p.height, 240);
    EXPECT_EQ(p.videoPackets, 50);
    EXPECT_NEAR(p.videoSeconds, 2.0, 0.05);
    EXPECT_NEAR(p.audioSeconds, 2.0, 0.1);
    ASSERT_FALSE(p.firstFrame.pixels.empty());
    EXPECT_NEAR(p.firstFrame.at(160, 120)[0], 200, 12);
    EXPECT_NEAR(p.firstFrame.at(160, 120)[2], 40, 12);
    // the sound written beside the pictures it goes with, as in an utterance's export
    std::cout << "screen recording: streams interleaved within " << p.worstInterleaveSeconds
              << " s\n";
    EXPECT_LT(p.worstInterleaveSeconds, 0.25);
}

TEST(ScreenRecorder, ScalesLargeScreensAndLeavesNothingWhenNotFinished) {
    test::TempDir dir;
    {
        ScreenRecorder recorder(dir.path() / "big.mp4", 1080, 1920, 22050);
        std::vector<uint8_t> screen(1080 * 1920 * 4, 128);
        recorder.addFrame(screen.data(), 1080 * 4);
        recorder.finish();
    }
    const Probe p = probe(dir.path() / "big.mp4");
    EXPECT_EQ(p.width, 720);
    EXPECT_EQ(p.height, 1280);
    {
        ScreenRecorder abandoned(dir.path() / "gone.mp4", 320, 240, 22050);
        std::vector<uint8_t> screen(320 * 240 * 4, 128);
        abandoned.addFrame(screen.data(), 320 * 4);
    }
    EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir.path()),
                            std::filesystem::directory_iterator()),
              1)
        << "only big.mp4: the abandoned recording left no file";
    EXPECT_THROW(ScreenRecorder(dir.path() / "x.mp4", 8, 8, 22050), std::invalid_argument);
}

}  // namespace
}  // namespace rosto::video_export
