#include "rosto/video_export/video_export.hpp"

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

#include <cmath>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "rosto/core/file_io.hpp"
#include "rosto/synth/renderer.hpp"

namespace rosto::video_export {

namespace {

std::string errorText(int code) {
    char buffer[AV_ERROR_MAX_STRING_SIZE] = {};
    av_strerror(code, buffer, sizeof buffer);
    return buffer;
}

void check(int code, const char* what) {
    if (code < 0) {
        throw std::runtime_error(std::string("video export: ") + what + ": " + errorText(code));
    }
}

struct CodecContextDeleter {
    void operator()(AVCodecContext* c) const { avcodec_free_context(&c); }
};
struct FrameDeleter {
    void operator()(AVFrame* f) const { av_frame_free(&f); }
};
struct PacketDeleter {
    void operator()(AVPacket* p) const { av_packet_free(&p); }
};
struct SwsDeleter {
    void operator()(SwsContext* s) const { sws_freeContext(s); }
};
struct SwrDeleter {
    void operator()(SwrContext* s) const { swr_free(&s); }
};
using CodecContext = std::unique_ptr<AVCodecContext, CodecContextDeleter>;
using Frame = std::unique_ptr<AVFrame, FrameDeleter>;

// The muxer of the output file (a temporary beside the target, put in place by the caller).
class Muxer {
  public:
    explicit Muxer(const std::filesystem::path& path) : path_(path) {
        check(avformat_alloc_output_context2(&context_, nullptr, "mp4", path.c_str()),
              "cannot create an MP4 muxer");
    }
    ~Muxer() {
        if (opened_) {
            avio_closep(&context_->pb);
        }
        avformat_free_context(context_);
    }
    Muxer(const Muxer&) = delete;
    Muxer& operator=(const Muxer&) = delete;
    AVFormatContext* get() const { return context_; }
    bool wantsGlobalHeader() const { return (context_->oformat->flags & AVFMT_GLOBALHEADER) != 0; }
    void open() {
        check(avio_open(&context_->pb, path_.c_str(), AVIO_FLAG_WRITE),
              ("cannot open " + path_.string()).c_str());
        opened_ = true;
        AVDictionary* options = nullptr;
        av_dict_set(&options, "movflags", "+faststart", 0);  // the index first: plays while loading
        const int header = avformat_write_header(context_, &options);
        av_dict_free(&options);
        check(header, "cannot write the MP4 header");
    }
    void finish() {
        check(av_write_trailer(context_), "cannot finish the MP4 file");
        opened_ = false;
        check(avio_closep(&context_->pb), "cannot finish the MP4 file");
    }

  private:
    std::filesystem::path path_;
    AVFormatContext* context_ = nullptr;
    bool opened_ = false;
};

// One encoder and its stream in the muxer.
struct Encoder {
    CodecContext codec;
    AVStream* stream = nullptr;

    // Sends `frame` (nullptr: flush) and writes every packet that comes out.
    void send(AVFrame* frame, AVFormatContext* format, AVPacket* packet, const char* what) {
        check(avcodec_send_frame(codec.get(), frame), what);
        for (;;) {
            const int r = avcodec_receive_packet(codec.get(), packet);
            if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) {
                return;
            }
            check(r, "encoding failed");
            av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
            packet->stream_index = stream->index;
            check(av_interleaved_write_frame(format, packet), "cannot write to the file");
        }
    }
};

Encoder openEncoder(Muxer& muxer, const AVCodec* codec,
                    const std::function<void(AVCodecContext*)>& setUp, const char* what) {
    Encoder e;
    e.stream = avformat_new_stream(muxer.get(), nullptr);
    e.codec.reset(avcodec_alloc_context3(codec));
    if (e.stream == nullptr || !e.codec) {
        throw std::runtime_error(std::string("video export: out of memory for the ") + what);
    }
    setUp(e.codec.get());
    if (muxer.wantsGlobalHeader()) {
        e.codec->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    check(avcodec_open2(e.codec.get(), codec, nullptr),
          (std::string("cannot open the ") + what).c_str());
    check(avcodec_parameters_from_context(e.stream->codecpar, e.codec.get()), what);
    e.stream->time_base = e.codec->time_base;
    return e;
}

// Video: H.264, yuv420p (what browsers decode), a key frame every two seconds.
// `live`: frames come as they happen (a screen recording): no look-ahead, no B-frames, so the
// encoder keeps no queue of frames and little memory.
Encoder openVideo(Muxer& muxer, int width, int height, int fps, bool live = false) {
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (h264 == nullptr) {
        h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
    }
    if (h264 == nullptr) {
        throw std::runtime_error(
            "video export: no H.264 encoder in this FFmpeg (libavcodec with libx264 is needed)");
    }
    return openEncoder(
        muxer, h264,
        [&](AVCodecContext* c) {
            c->width = width;
            c->height = height;
            c->time_base = {1, fps};
            c->framerate = {fps, 1};
            c->pix_fmt = AV_PIX_FMT_YUV420P;
            c->gop_size = 2 * fps;
            av_opt_set(c->priv_data, "preset", "veryfast", 0);
            av_opt_set(c->priv_data, "crf", "20", 0);
            if (live) {
                av_opt_set(c->priv_data, "tune", "zerolatency", 0);
                c->thread_count = 1;  // the recording runs beside the kiosk's own threads
            }
        },
        "H.264 encoder");
}

// Audio: AAC, mono, at the utterance's rate.
Encoder openAudio(Muxer& muxer, int sampleRate) {
    const AVCodec* aac = avcodec_find_encoder(AV_CODEC_ID_AAC);
    if (aac == nullptr) {
        throw std::runtime_error("video export: no AAC encoder in this FFmpeg");
    }
    return openEncoder(
        muxer, aac,
        [&](AVCodecContext* c) {
            c->sample_fmt = AV_SAMPLE_FMT_FLTP;
            c->sample_rate = sampleRate;
            c->bit_rate = 96000;
            av_channel_layout_default(&c->ch_layout, 1);
            c->time_base = {1, sampleRate};
            // FFmpeg's fast coder: speech at 96 kbit/s mono keeps its quality, and the default
            // search took a tenth of the export's time
            av_opt_set(c->priv_data, "aac_coder", "fast", 0);
        },
        "AAC encoder");
}

// The utterance's int16 samples into the AAC encoder in frames of the encoder's size, converted
// by libswresample; fed up to a sample, so that audio and video stay interleaved.
class AudioFeed {
  public:
    AudioFeed(Encoder& encoder, const synth::Utterance& utterance)
        : encoder_(encoder), samples_(utterance.samples) {
        AVCodecContext* audio = encoder.codec.get();
        SwrContext* raw = nullptr;
        AVChannelLayout mono;
        av_channel_layout_default(&mono, 1);
        check(swr_alloc_set_opts2(&raw, &audio->ch_layout, AV_SAMPLE_FMT_FLTP, utterance.sampleRate,
                                  &mono, AV_SAMPLE_FMT_S16, utterance.sampleRate, 0, nullptr),
              "resampler");
        swr_.reset(raw);
        check(swr_init(swr_.get()), "resampler");
        pcm_.reset(av_frame_alloc());
        pcm_->format = AV_SAMPLE_FMT_FLTP;
        pcm_->nb_samples = audio->frame_size > 0 ? audio->frame_size : 1024;
        pcm_->sample_rate = utterance.sampleRate;
        check(av_channel_layout_copy(&pcm_->ch_layout, &audio->ch_layout), "audio layout");
        check(av_frame_get_buffer(pcm_.get(), 0), "audio frame buffer");
        chunk_.resize(static_cast<size_t>(pcm_->nb_samples));
    }

    void encodeUntil(long untilSample, AVFormatContext* format, AVPacket* packet) {
        const long count = static_cast<long>(samples_.size());
        while (next_ < count && next_ < untilSample) {
            check(av_frame_make_writable(pcm_.get()), "audio frame");
            const long n = std::min<long>(pcm_->nb_samples, count - next_);
            std::fill(chunk_.begin(), chunk_.end(), int16_t{0});  // the last one padded
            std::memcpy(chunk_.data(), samples_.data() + next_, static_cast<size_t>(n) * 2);
            const uint8_t* in[] = {reinterpret_cast<const uint8_t*>(chunk_.data())};
            check(swr_convert(swr_.get(), pcm_->data, pcm_->nb_samples, in, pcm_->nb_samples),
                  "audio conversion");
            pcm_->pts = next_;
            encoder_.send(pcm_.get(), format, packet, "audio encoding");
            next_ += pcm_->nb_samples;
        }
    }

  private:
    Encoder& encoder_;
    const std::vector<int16_t>& samples_;
    std::unique_ptr<SwrContext, SwrDeleter> swr_;
    Frame pcm_;
    std::vector<int16_t> chunk_;
    long next_ = 0;
};

// The picture of each frame: the face scaled to fit the video, letterboxed with its own
// backdrop, then converted to yuv420p. Only the mouth-and-chin crop changes from frame to frame:
// the whole face is scaled and converted once, then per frame only the crop with a margin of
// unchanged face around it (the mask makes the crop's border the base face, so no seam can
// show): scaled, and converted into the same place of the picture (whole chroma blocks).
class FaceCanvas {
  public:
    FaceCanvas(const synth::ImageBase& base, int width, int height)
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
        setUpRegion();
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
        uint8_t* planes[] = {
            yuv_->data[0] + static_cast<ptrdiff_t>(yuvY_) * yuv_->linesize[0] + yuvX_,
            yuv_->data[1] + static_cast<ptrdiff_t>(yuvY_ / 2) * yuv_->linesize[1] + yuvX_ / 2,
            yuv_->data[2] + static_cast<ptrdiff_t>(yuvY_ / 2) * yuv_->linesize[2] + yuvX_ / 2};
        sws_scale(regionToYuv_.get(), rows, stride, 0, yuvH_, planes, yuv_->linesize);
        return yuv_.get();
    }

  private:
    // libswscale's SIMD paths read and write whole vectors past a row's end: aligned strides and
    // a padded tail keep them inside our buffers.
    static constexpr int kAlign = 64;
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

    // Letterbox with the backdrop itself: each row's edge pixels carried out to the frame's edge,
    // the top and bottom rows up and down, so its gradient continues. The backdrop ends where an
    // edge pixel changes abruptly (a shoulder reaching the image's edge): below that the
    // backdrop's last colour goes on, not a stretched shoulder.
    void letterbox() {
        const auto jump = [](const uint8_t* a, const uint8_t* b) {
            return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 24;
        };
        int leftFrom = offsetY_;
        int rightFrom = offsetY_;
        const int right = offsetX_ + fitW_ - 1;
        for (int y = offsetY_; y < offsetY_ + fitH_; ++y) {
            if (!jump(pixelAt(offsetX_, y), pixelAt(offsetX_, leftFrom))) {
                leftFrom = y;
            }
            if (!jump(pixelAt(right, y), pixelAt(right, rightFrom))) {
                rightFrom = y;
            }
            for (int x = 0; x < offsetX_; ++x) {
                std::memcpy(pixelAt(x, y), pixelAt(offsetX_, leftFrom), 4);
            }
            for (int x = right + 1; x < width_; ++x) {
                std::memcpy(pixelAt(x, y), pixelAt(right, rightFrom), 4);
            }
        }
        for (int y = 0; y < height_; ++y) {
            const int from = std::clamp(y, offsetY_, offsetY_ + fitH_ - 1);
            if (from != y) {
                std::memcpy(pixelAt(0, y), pixelAt(0, from), static_cast<size_t>(width_) * 4);
            }
        }
    }

    void setUpRegion() {
        const int margin = 8;
        regionX_ = std::max(0, base_.cropX - margin);
        regionY_ = std::max(0, base_.cropY - margin);
        regionW_ = std::min(base_.face.width, base_.cropX + base_.cropWidth() + margin) - regionX_;
        regionH_ =
            std::min(base_.face.height, base_.cropY + base_.cropHeight() + margin) - regionY_;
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
    std::unique_ptr<SwsContext, SwsDeleter> toFitRegion_, regionToYuv_;
    Frame yuv_;
};

}  // namespace

ExportReport exportVideo(const synth::Utterance& utterance, const synth::VisemeTrack& track,
                         const synth::ImageBase& base, const std::filesystem::path& out,
                         const ExportOptions& options) {
    av_log_set_level(AV_LOG_ERROR);  // the encoders' statistics are not the user's business
    const auto within = [](int v, int low, int high) { return v >= low && v <= high; };
    if (!within(options.fps, 1, 240) || !(options.width == 0 || within(options.width, 16, 7680)) ||
        !(options.height == 0 || within(options.height, 16, 4320)) || utterance.sampleRate <= 0) {
        throw std::invalid_argument(
            "video export: expected 1-240 fps, a size from 16x16 to "
            "7680x4320 (or the face's) and audio with a sample rate");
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
    FaceCanvas canvas(base, width, height);
    AudioFeed feed(audio, utterance);
    std::unique_ptr<AVPacket, PacketDeleter> packet(av_packet_alloc());

    const long frames = synth::frameCount(std::max(track.endMs, utterance.audioMs()), fps);
    synth::Renderer renderer(base);
    synth::RgbaImage frame;
    for (long i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) * 1000 / fps;
        feed.encodeUntil(
            static_cast<long>(std::ceil((t + 1000.0 / fps) * utterance.sampleRate / 1000)), format,
            packet.get());
        renderer.renderFrame(synth::poseAt(track, base, t), frame);
        AVFrame* picture = canvas.compose(frame);
        picture->pts = i;
        video.send(picture, format, packet.get(), "video encoding");
        if (options.progress) {
            options.progress(static_cast<double>(i + 1) / static_cast<double>(frames));
        }
    }
    feed.encodeUntil(static_cast<long>(utterance.samples.size()), format, packet.get());
    audio.send(nullptr, format, packet.get(), "audio flush");
    video.send(nullptr, format, packet.get(), "video flush");
    muxer.finish();
    file.commit();
    return {frames, 1000.0 * static_cast<double>(frames) / fps, utterance.audioMs()};
}

struct ScreenRecorder::Impl {
    Impl(const std::filesystem::path& out, int screenW, int screenH, int rate, int framesPerS,
         int maxSide)
        : file(out),
          muxer(file.temporary()),
          screenWidth(screenW),
          screenHeight(screenH),
          fps(framesPerS),
          sampleRate(rate) {
        const double scale =
            std::min(1.0, static_cast<double>(maxSide) / std::max(screenW, screenH));
        width = std::max(16, static_cast<int>(screenW * scale) & ~1);
        height = std::max(16, static_cast<int>(screenH * scale) & ~1);
        video = openVideo(muxer, width, height, fps, true);
        audio = openAudio(muxer, sampleRate);
        muxer.open();
        toYuv.reset(sws_getContext(screenW, screenH, AV_PIX_FMT_RGBA, width, height,
                                   AV_PIX_FMT_YUV420P, SWS_BILINEAR, nullptr, nullptr, nullptr));
        SwrContext* raw = nullptr;
        AVChannelLayout mono;
        av_channel_layout_default(&mono, 1);
        check(swr_alloc_set_opts2(&raw, &audio.codec->ch_layout, AV_SAMPLE_FMT_FLTP, sampleRate,
                                  &mono, AV_SAMPLE_FMT_S16, sampleRate, 0, nullptr),
              "resampler");
        swr.reset(raw);
        check(swr_init(swr.get()), "resampler");
        if (!toYuv) {
            throw std::runtime_error("video export: cannot set up the colour conversion");
        }
        yuv.reset(av_frame_alloc());
        yuv->format = AV_PIX_FMT_YUV420P;
        yuv->width = width;
        yuv->height = height;
        check(av_frame_get_buffer(yuv.get(), 0), "frame buffer");
        pcm.reset(av_frame_alloc());
        pcm->format = AV_SAMPLE_FMT_FLTP;
        pcm->nb_samples = audio.codec->frame_size > 0 ? audio.codec->frame_size : 1024;
        pcm->sample_rate = sampleRate;
        check(av_channel_layout_copy(&pcm->ch_layout, &audio.codec->ch_layout), "audio layout");
        check(av_frame_get_buffer(pcm.get(), 0), "audio frame buffer");
        packet.reset(av_packet_alloc());
        worker = std::thread([this] { work(); });
    }

    // Encodes whole audio frames from `pending`; with `flush`, the rest padded with silence.
    void encodeAudio(bool flush) {
        const size_t n = static_cast<size_t>(pcm->nb_samples);
        while (pending.size() >= n || (flush && !pending.empty())) {
            pending.resize(std::max(pending.size(), n), 0);
            check(av_frame_make_writable(pcm.get()), "audio frame");
            const uint8_t* in[] = {reinterpret_cast<const uint8_t*>(pending.data())};
            check(swr_convert(swr.get(), pcm->data, pcm->nb_samples, in, pcm->nb_samples),
                  "audio conversion");
            pcm->pts = audioSamples;
            audio.send(pcm.get(), muxer.get(), packet.get(), "audio encoding");
            audioSamples += pcm->nb_samples;
            pending.erase(pending.begin(), pending.begin() + static_cast<long>(n));
        }
    }

    core::AtomicFile file;
    Muxer muxer;
    Encoder video, audio;
    int screenWidth, screenHeight, width = 0, height = 0, fps, sampleRate;
    std::unique_ptr<SwsContext, SwsDeleter> toYuv;
    std::unique_ptr<SwrContext, SwrDeleter> swr;
    Frame yuv, pcm;
    std::unique_ptr<AVPacket, PacketDeleter> packet;
    std::vector<int16_t> pending;  // audio not yet a whole encoder frame

    // The recorder's thread: a short queue, so a slow encoder holds the caller back rather than
    // filling memory with frames.
    struct Job {
        std::vector<uint8_t> pixels;  // a frame, or
        int stride = 0;
        std::vector<int16_t> sound;  // sound
    };
    static constexpr size_t kQueued = 3;
    std::mutex mutex;
    std::condition_variable changed;
    std::deque<Job> jobs;
    std::vector<std::vector<uint8_t>> spare;  // frame buffers to reuse
    bool stopping = false;
    std::string error;  // of the recorder's thread, reported by the next call
    std::thread worker;

    std::vector<uint8_t> takeBuffer() {
        const std::lock_guard<std::mutex> lock(mutex);
        if (spare.empty()) {
            return {};
        }
        std::vector<uint8_t> b = std::move(spare.back());
        spare.pop_back();
        return b;
    }

    void push(Job job) {
        std::unique_lock<std::mutex> lock(mutex);
        changed.wait(lock, [this] { return jobs.size() < kQueued || !error.empty(); });
        if (!error.empty()) {
            throw std::runtime_error(error);
        }
        jobs.push_back(std::move(job));
        changed.notify_all();
    }

    void work() {
        for (;;) {
            Job job;
            {
                std::unique_lock<std::mutex> lock(mutex);
                changed.wait(lock, [this] { return !jobs.empty() || stopping; });
                if (jobs.empty()) {
                    return;
                }
                job = std::move(jobs.front());
                jobs.pop_front();
                changed.notify_all();
            }
            try {
                if (!job.pixels.empty()) {
                    encodeFrame(job);
                } else {
                    pending.insert(pending.end(), job.sound.begin(), job.sound.end());
                    encodeAudio(false);
                }
            } catch (const std::exception& e) {
                const std::lock_guard<std::mutex> lock(mutex);
                error = e.what();
                jobs.clear();
                changed.notify_all();
                return;
            }
            const std::lock_guard<std::mutex> lock(mutex);
            if (!job.pixels.empty() && spare.size() < kQueued) {
                spare.push_back(std::move(job.pixels));
            }
        }
    }

    void encodeFrame(const Job& job) {
        check(av_frame_make_writable(yuv.get()), "video frame");
        const uint8_t* rows[] = {job.pixels.data()};
        const int strides[] = {job.stride};
        sws_scale(toYuv.get(), rows, strides, 0, screenHeight, yuv->data, yuv->linesize);
        yuv->pts = frames++;
        video.send(yuv.get(), muxer.get(), packet.get(), "video encoding");
    }

    // Everything queued written; rethrows the thread's error.
    void stopWorker() {
        {
            const std::lock_guard<std::mutex> lock(mutex);
            stopping = true;
            changed.notify_all();
        }
        if (worker.joinable()) {
            worker.join();
        }
        if (!error.empty()) {
            throw std::runtime_error(error);
        }
    }

    ~Impl() {
        try {
            stopWorker();
        } catch (const std::exception&) {
            // an unfinished recording is thrown away with its error
        }
    }
    long frames = 0;
    long audioSamples = 0;
    long audioAdded = 0;
    bool finished = false;
};

ScreenRecorder::ScreenRecorder(const std::filesystem::path& out, int screenWidth, int screenHeight,
                               int sampleRate, int fps, int maxSide) {
    av_log_set_level(AV_LOG_ERROR);
    if (screenWidth < 16 || screenHeight < 16 || screenWidth > 7680 || screenHeight > 4320 ||
        sampleRate < 8000 || sampleRate > 192000 || fps < 1 || fps > 120 || maxSide < 16) {
        throw std::invalid_argument(
            "screen recorder: expected a screen from 16x16 to 7680x4320, 8-192 kHz audio and "
            "1-120 fps");
    }
    impl_ = std::make_unique<Impl>(out, screenWidth, screenHeight, sampleRate, fps, maxSide);
}

ScreenRecorder::~ScreenRecorder() = default;

int ScreenRecorder::fps() const {
    return impl_->fps;
}

int ScreenRecorder::sampleRate() const {
    return impl_->sampleRate;
}

// The caller's thread copies; the recorder's thread converts, encodes and writes, in order.
void ScreenRecorder::addFrame(const uint8_t* rgba, int stride) {
    Impl& m = *impl_;
    Impl::Job job;
    const size_t row = static_cast<size_t>(m.screenWidth) * 4;
    // libswscale's SIMD paths read past a row's end: an aligned, padded copy
    job.stride = static_cast<int>((row + 63) / 64 * 64);
    job.pixels = m.takeBuffer();
    job.pixels.resize(static_cast<size_t>(job.stride) * m.screenHeight + 64);
    for (int y = 0; y < m.screenHeight; ++y) {
        std::memcpy(&job.pixels[static_cast<size_t>(y) * job.stride],
                    rgba + static_cast<size_t>(y) * stride, row);
    }
    m.push(std::move(job));
}

void ScreenRecorder::addAudio(const int16_t* samples, size_t count) {
    Impl& m = *impl_;
    Impl::Job job;
    job.sound.assign(samples, samples + count);
    m.audioAdded += static_cast<long>(count);
    m.push(std::move(job));
}

ExportReport ScreenRecorder::finish() {
    Impl& m = *impl_;
    if (m.finished) {
        throw std::logic_error("screen recorder: finished twice");
    }
    m.finished = true;
    m.stopWorker();
    m.encodeAudio(true);
    m.audio.send(nullptr, m.muxer.get(), m.packet.get(), "audio flush");
    m.video.send(nullptr, m.muxer.get(), m.packet.get(), "video flush");
    m.muxer.finish();
    m.file.commit();
    return {m.frames, 1000.0 * static_cast<double>(m.frames) / m.fps,
            1000.0 * static_cast<double>(m.audioAdded) / m.sampleRate};
}

}  // namespace rosto::video_export
