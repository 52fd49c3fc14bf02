// An utterance and its face as MP4: every frame rendered at the video's rate, the sound fed up
// to each frame's end so that the two stay interleaved.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <stdexcept>

#include "libav.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/frame_rate.hpp"
#include "rosto/synth/expression.hpp"
#include "rosto/synth/gaze.hpp"
#include "rosto/synth/head_motion.hpp"
#include "rosto/synth/renderer.hpp"
#include "rosto/video_export/video_export.hpp"

namespace rosto::video_export {

using namespace libav;

namespace {

// The picture of each frame: the face scaled to fit the video, letterboxed with its own
// backdrop, then converted to yuv420p. Only the mouth-and-chin crop changes from frame to frame:
// the whole face is scaled and converted once, then per frame only the crop with a margin of
// unchanged face around it (the mask makes the crop's border the base face, so no seam can
// show): scaled, and converted into the same place of the picture (whole chroma blocks).
class FaceCanvas {
  public:
    // `moving`: the head moves, so every row above the neck's band changes each frame, not only
    // the mouth's crop.
    FaceCanvas(const synth::ImageBase& base, int width, int height,
               const synth::HeadFrame* moving = nullptr)
        : base_(base), width_(width), height_(height) {
        scale_ = std::min(static_cast<double>(width) / base.face.width,
                          static_cast<double>(height) / base.face.height);
        fitW_ = std::max(2, static_cast<int>(base.face.width * scale_) & ~1);
        fitH_ = std::max(2, static_cast<int>(base.face.height * scale_) & ~1);
        offsetX_ = (width - fitW_) / 2;
        offsetY_ = (height - fitH_) / 2;
        canvasStride_ = aligned(width * 4);
        fittedStride_ = aligned(fitW_ * 4);
        sourceStride_ = aligned(base.face.width * 4);
        canvas_.resize(static_cast<size_t>(canvasStride_) * height + kAlign);
        fitted_.resize(static_cast<size_t>(fittedStride_) * fitH_ + kAlign);
        source_.resize(static_cast<size_t>(sourceStride_) * base.face.height + kAlign);
        const std::unique_ptr<SwsContext, SwsDeleter> toYuv(
            sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                           SWS_FAST_BILINEAR, nullptr, nullptr, nullptr));
        const std::unique_ptr<SwsContext, SwsDeleter> toFit(
            sws_getContext(base.face.width, base.face.height, AV_PIX_FMT_RGBA, fitW_, fitH_,
                           AV_PIX_FMT_RGBA, SWS_FAST_BILINEAR, nullptr, nullptr, nullptr));
        if (!toFit || !toYuv) {
            throw std::runtime_error("video export: cannot set up the colour conversion");
        }
        scaleInto(toFit.get(), base.face, 0, 0, base.face.width, base.face.height);
        paste(0, 0, fitW_, fitH_);
        letterbox();
        setUpRegion(moving);
        yuv_.reset(av_frame_alloc());
        yuv_->format = AV_PIX_FMT_YUV420P;
        yuv_->width = width;
        yuv_->height = height;
        check(av_frame_get_buffer(yuv_.get(), 0), "frame buffer");
        const uint8_t* rows[] = {canvas_.data()};
        const int stride[] = {canvasStride_};
        sws_scale(toYuv.get(), rows, stride, 0, height_, yuv_->data, yuv_->linesize);
    }

    // The next video frame: the rendered face `frame` in place of the crop region.
    AVFrame* compose(const synth::RgbaImage& frame) {
        scaleInto(toFitRegion_.get(), frame, regionX_, regionY_, regionW_, regionH_);
        paste(scaledX_, scaledY_, scaledW_, scaledH_);
        check(av_frame_make_writable(yuv_.get()), "video frame");
        const uint8_t* rows[] = {pixelAt(yuvX_, yuvY_)};
        const int stride[] = {canvasStride_};
        // converted into planes of its own: libswscale writes whole vector runs past a row's
        // end, which in the picture itself would overwrite the face beside the region
        uint8_t* scratch[] = {regionPlanes_[0].data(), regionPlanes_[1].data(),
                              regionPlanes_[2].data()};
        sws_scale(regionToYuv_.get(), rows, stride, 0, yuvH_, scratch, regionStrides_);
        for (int plane = 0; plane < 3; ++plane) {
            const int shift = plane == 0 ? 0 : 1;
            av_image_copy_plane(yuv_->data[plane] +
                                    static_cast<ptrdiff_t>(yuvY_ >> shift) * yuv_->linesize[plane] +
                                    (yuvX_ >> shift),
                                yuv_->linesize[plane], scratch[plane], regionStrides_[plane],
                                yuvW_ >> shift, yuvH_ >> shift);
        }
        return yuv_.get();
    }

  private:
    // libswscale's SIMD paths read and write whole vectors past a row's end: aligned strides and
    // a padded tail keep them inside our buffers.
    static constexpr int kAlign = 64;
    static constexpr int kEdgeColumns = 8;  // averaged for the letterbox's colour
    static int aligned(int bytes) { return (bytes + kAlign - 1) / kAlign * kAlign; }

    uint8_t* pixelAt(int x, int y) {
        return &canvas_[static_cast<size_t>(y) * canvasStride_ + static_cast<size_t>(x) * 4];
    }

    void scaleInto(SwsContext* context, const synth::RgbaImage& image, int x0, int y0, int w,
                   int h) {
        for (int y = 0; y < h; ++y) {
            std::memcpy(&source_[static_cast<size_t>(y) * sourceStride_], image.at(x0, y0 + y),
                        static_cast<size_t>(w) * 4);
        }
        const uint8_t* sourceRows[] = {source_.data()};
        const int sourceStride[] = {sourceStride_};
        uint8_t* fit[] = {fitted_.data()};
        const int fitStride[] = {fittedStride_};
        sws_scale(context, sourceRows, sourceStride, 0, h, fit, fitStride);
    }

    void paste(int x, int y, int w, int h) {
        for (int row = 0; row < h; ++row) {
            std::memcpy(pixelAt(offsetX_ + x, offsetY_ + y + row),
                        &fitted_[static_cast<size_t>(row) * fittedStride_],
                        static_cast<size_t>(w) * 4);
        }
    }

    // Letterbox with the backdrop itself, blurred: each row's edge colour carried out to the
    // frame's edge, averaged over the rows around it, so that a photo's grain or a strand of
    // hair at the edge is not drawn out into a streak; the top and bottom rows go up and down,
    // so the gradient continues. The backdrop ends where an edge pixel changes abruptly (a
    // shoulder reaching the image's edge): below that the backdrop's last colour goes on.
    void letterbox() {
        using Colour = std::array<int, 3>;
        // the outermost columns' mean (a camera's grain, not one pixel's), side -1 left, +1 right
        const auto edgeOf = [&](int y, int side) {
            Colour sum{0, 0, 0};
            for (int k = 0; k < kEdgeColumns; ++k) {
                const uint8_t* px = pixelAt(side < 0 ? offsetX_ + k : offsetX_ + fitW_ - 1 - k, y);
                for (size_t c = 0; c < 3; ++c) {
                    sum[c] += px[c];
                }
            }
            for (int& v : sum) {
                v /= kEdgeColumns;
            }
            return sum;
        };
        const auto jump = [](const Colour& a, const Colour& b) {
            return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 24;
        };
        const int right = offsetX_ + fitW_ - 1;
        std::vector<Colour> leftColour(static_cast<size_t>(fitH_));
        std::vector<Colour> rightColour(static_cast<size_t>(fitH_));
        Colour left = edgeOf(offsetY_, -1);
        Colour rightEdge = edgeOf(offsetY_, 1);
        for (int y = offsetY_; y < offsetY_ + fitH_; ++y) {
            if (const Colour l = edgeOf(y, -1); !jump(l, left)) {
                left = l;
            }
            if (const Colour r = edgeOf(y, 1); !jump(r, rightEdge)) {
                rightEdge = r;
            }
            leftColour[static_cast<size_t>(y - offsetY_)] = left;
            rightColour[static_cast<size_t>(y - offsetY_)] = rightEdge;
        }
        const int radius = std::max(4, fitH_ / 12);
        const auto blurred = [&](const std::vector<Colour>& colours, int row) {
            std::array<uint8_t, 4> out{0, 0, 0, 255};
            const int from = std::max(0, row - radius);
            const int to = std::min(fitH_ - 1, row + radius);
            const int count = to - from + 1;
            for (size_t c = 0; c < 3; ++c) {
                int sum = 0;
                for (int r = from; r <= to; ++r) {
                    sum += colours[static_cast<size_t>(r)][c];
                }
                out[c] = static_cast<uint8_t>((sum + count / 2) / count);
            }
            return out;
        };
        for (int y = offsetY_; y < offsetY_ + fitH_; ++y) {
            const auto l = blurred(leftColour, y - offsetY_);
            const auto r = blurred(rightColour, y - offsetY_);
            for (int x = 0; x < offsetX_; ++x) {
                std::memcpy(pixelAt(x, y), l.data(), 4);
            }
            for (int x = right + 1; x < width_; ++x) {
                std::memcpy(pixelAt(x, y), r.data(), 4);
            }
        }
        for (int y = 0; y < height_; ++y) {
            const int from = std::clamp(y, offsetY_, offsetY_ + fitH_ - 1);
            if (from != y) {
                std::memcpy(pixelAt(0, y), pixelAt(0, from), static_cast<size_t>(width_) * 4);
            }
        }
    }

    void setUpRegion(const synth::HeadFrame* moving) {
        const int margin = 8;
        regionX_ = std::max(0, base_.cropX - margin);
        regionY_ = std::max(0, base_.cropY - margin);
        int right = std::min(base_.face.width, base_.cropX + base_.cropWidth() + margin);
        int bottom = std::min(base_.face.height, base_.cropY + base_.cropHeight() + margin);
        if (moving != nullptr) {
            regionX_ = regionY_ = 0;
            right = base_.face.width;
            bottom = std::clamp(static_cast<int>(std::ceil(moving->neckY + moving->band)) + margin,
                                bottom, base_.face.height);
        }
        regionW_ = right - regionX_;
        regionH_ = bottom - regionY_;
        scaledX_ = static_cast<int>(std::lround(regionX_ * scale_));
        scaledY_ = static_cast<int>(std::lround(regionY_ * scale_));
        scaledW_ = std::min(fitW_ - scaledX_, static_cast<int>(std::lround(regionW_ * scale_)));
        scaledH_ = std::min(fitH_ - scaledY_, static_cast<int>(std::lround(regionH_ * scale_)));
        toFitRegion_.reset(sws_getContext(regionW_, regionH_, AV_PIX_FMT_RGBA, scaledW_, scaledH_,
                                          AV_PIX_FMT_RGBA, SWS_FAST_BILINEAR, nullptr, nullptr,
                                          nullptr));
        // the same region in the picture, widened to whole 2x2 chroma blocks
        yuvX_ = (offsetX_ + scaledX_) & ~1;
        yuvY_ = (offsetY_ + scaledY_) & ~1;
        yuvW_ = std::min(width_, (offsetX_ + scaledX_ + scaledW_ + 1) & ~1) - yuvX_;
        yuvH_ = std::min(height_, (offsetY_ + scaledY_ + scaledH_ + 1) & ~1) - yuvY_;
        for (int plane = 0; plane < 3; ++plane) {
            const int shift = plane == 0 ? 0 : 1;
            regionStrides_[plane] = aligned((yuvW_ >> shift) + kAlign);
            regionPlanes_[plane].assign(
                static_cast<size_t>(regionStrides_[plane]) * ((yuvH_ >> shift) + 2) + kAlign, 0);
        }
        regionToYuv_.reset(sws_getContext(yuvW_, yuvH_, AV_PIX_FMT_RGBA, yuvW_, yuvH_,
                                          AV_PIX_FMT_YUV420P, SWS_FAST_BILINEAR, nullptr, nullptr,
                                          nullptr));
        if (!toFitRegion_ || !regionToYuv_) {
            throw std::runtime_error("video export: cannot set up the scaler");
        }
    }

    const synth::ImageBase& base_;
    int width_, height_;
    double scale_ = 1;
    int fitW_ = 0, fitH_ = 0, offsetX_ = 0, offsetY_ = 0;
    int canvasStride_ = 0, fittedStride_ = 0, sourceStride_ = 0;
    int regionX_ = 0, regionY_ = 0, regionW_ = 0, regionH_ = 0;
    int scaledX_ = 0, scaledY_ = 0, scaledW_ = 0, scaledH_ = 0;
    int yuvX_ = 0, yuvY_ = 0, yuvW_ = 0, yuvH_ = 0;
    std::vector<uint8_t> canvas_, fitted_, source_;
    std::vector<uint8_t> regionPlanes_[3];  // the region in yuv420p, before it is copied in
    int regionStrides_[3] = {0, 0, 0};
    std::unique_ptr<SwsContext, SwsDeleter> toFitRegion_, regionToYuv_;
    Frame yuv_;
};

}  // namespace

ExportReport exportVideo(const synth::Utterance& utterance, const synth::VisemeTrack& track,
                         const synth::ImageBase& base, const std::filesystem::path& out,
                         const ExportOptions& options) {
    av_log_set_level(AV_LOG_ERROR);  // the encoders' statistics are not the user's business
    const auto within = [](int v, int low, int high) { return v >= low && v <= high; };
    if (!within(options.fps, core::kMinFps, core::kMaxFps) ||
        !(options.width == 0 || within(options.width, 16, 7680)) ||
        !(options.height == 0 || within(options.height, 16, 4320)) || utterance.sampleRate <= 0) {
        throw std::invalid_argument(
            "video export: expected " + std::to_string(core::kMinFps) + "-" +
            std::to_string(core::kMaxFps) +
            " fps, a size from 16x16 to 7680x4320 (or the face's) and audio with a sample rate");
    }
    const int fps = options.fps;
    const int width = (options.width > 0 ? options.width : base.face.width) & ~1;
    const int height = (options.height > 0 ? options.height : base.face.height) & ~1;
    core::AtomicFile file(out);
    Muxer muxer(file.temporary());
    AVFormatContext* format = muxer.get();
    Encoder video = openVideo(muxer, width, height, fps);
    Encoder audio = openAudio(muxer, utterance.sampleRate);
    muxer.open();
    const synth::HeadFrame head = synth::headFrameOf(base);
    const synth::HeadMotion motion = synth::HeadMotion::of(utterance, options.headMotion);
    const bool moves = options.headMotion > 0;
    const bool expressed = !options.expression.neutral();
    // what changes each frame: the rows down to the neck's band, all of them for an expression
    // (a cheek's lift may reach below the neck of a short face)
    synth::HeadFrame changing = head;
    if (expressed) {
        changing.neckY = base.face.height;
    }
    FaceCanvas canvas(base, width, height, moves || expressed ? &changing : nullptr);
    Packet packet(av_packet_alloc());
    AacFeed feed(audio, utterance.sampleRate, format, packet.get());
    // the sound up to `until`, in whole encoder frames (the last one may run past it)
    const long samples = static_cast<long>(utterance.samples.size());
    const auto feedUntil = [&](long until) {
        const long frame = feed.frameSize();
        const long to = std::min(samples, (until + frame - 1) / frame * frame);
        if (to > feed.appended()) {
            feed.append(utterance.samples.data() + feed.appended(),
                        static_cast<size_t>(to - feed.appended()));
        }
    };

    const long frames = synth::frameCount(std::max(track.endMs, utterance.audioMs()), fps);
    synth::Renderer renderer(base);
    // the eyes move with the head: on the customer, as in the kiosk
    const synth::EyeMap eyes = moves ? synth::EyeMap::of(base) : synth::EyeMap{};
    synth::GazePath gaze;
    synth::RgbaImage frame, withExpression, moved;
    for (long i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) * 1000 / fps;
        feedUntil(static_cast<long>(std::ceil((t + 1000.0 / fps) * utterance.sampleRate / 1000)));
        const synth::Pose pose = synth::poseAt(track, base, t);
        renderer.renderFrame(pose, frame);
        eyes.turn(frame, gaze.at(t / 1000));
        const synth::RgbaImage* shown = &frame;
        if (expressed) {
            synth::applyExpression(frame, options.expression, synth::featuresOf(base, pose.anchors),
                                   withExpression);
            shown = &withExpression;
        }
        if (moves) {
            synth::moveHead(*shown, motion.at(t), head, moved);
            shown = &moved;
        }
        AVFrame* picture = canvas.compose(*shown);
        picture->pts = i;
        video.send(picture, format, packet.get(), "video encoding");
        if (options.progress) {
            options.progress(static_cast<double>(i + 1) / static_cast<double>(frames));
        }
    }
    feedUntil(samples);
    feed.finish();
    video.send(nullptr, format, packet.get(), "video flush");
    muxer.finish();
    file.commit();
    return {frames, 1000.0 * static_cast<double>(frames) / fps, utterance.audioMs()};
}

}  // namespace rosto::video_export
