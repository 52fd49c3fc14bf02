#include "video_export.hpp"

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
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "rosto/synth/renderer.hpp"

namespace rosto::app {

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

// The output file and its muxer; closes and removes the temporary file unless committed.
class Output {
  public:
    explicit Output(const std::filesystem::path& path) : path_(path) {
        check(avformat_alloc_output_context2(&context_, nullptr, "mp4", path.c_str()),
              "cannot create an MP4 muxer");
    }
    ~Output() {
        if (context_ != nullptr) {
            if (opened_) {
                avio_closep(&context_->pb);
            }
            avformat_free_context(context_);
        }
        if (!committed_) {
            std::error_code ec;
            std::filesystem::remove(path_, ec);
        }
    }
    AVFormatContext* get() const { return context_; }
    void open() {
        check(avio_open(&context_->pb, path_.c_str(), AVIO_FLAG_WRITE),
              ("cannot open " + path_.string()).c_str());
        opened_ = true;
    }
    void commit() { committed_ = true; }

  private:
    std::filesystem::path path_;
    AVFormatContext* context_ = nullptr;
    bool opened_ = false;
    bool committed_ = false;
};

void drain(AVCodecContext* codec, AVStream* stream, AVFormatContext* format, AVPacket* packet) {
    for (;;) {
        const int r = avcodec_receive_packet(codec, packet);
        if (r == AVERROR(EAGAIN) || r == AVERROR_EOF) {
            return;
        }
        check(r, "encoding failed");
        av_packet_rescale_ts(packet, codec->time_base, stream->time_base);
        packet->stream_index = stream->index;
        check(av_interleaved_write_frame(format, packet), "cannot write to the file");
    }
}

}  // namespace

ExportReport exportVideo(const Utterance& utterance, const VisemeTrack& track,
                         const ImageBase& base, const std::filesystem::path& out,
                         const ExportOptions& options) {
    av_log_set_level(AV_LOG_ERROR);  // the encoders' statistics are not the user's business
    const int fps = options.fps;
    const int width = (options.width > 0 ? options.width : base.face.width) & ~1;
    const int height = (options.height > 0 ? options.height : base.face.height) & ~1;
    auto temporary = out;
    temporary += ".partial.mp4";
    Output output(temporary);
    AVFormatContext* format = output.get();

    // Video: H.264, yuv420p (what browsers decode), a key frame every two seconds.
    const AVCodec* h264 = avcodec_find_encoder_by_name("libx264");
    if (h264 == nullptr) {
        h264 = avcodec_find_encoder(AV_CODEC_ID_H264);
    }
    if (h264 == nullptr) {
        throw std::runtime_error(
            "video export: no H.264 encoder in this FFmpeg (libavcodec with libx264 is needed)");
    }
    AVStream* videoStream = avformat_new_stream(format, nullptr);
    CodecContext video(avcodec_alloc_context3(h264));
    video->width = width;
    video->height = height;
    video->time_base = {1, fps};
    video->framerate = {fps, 1};
    video->pix_fmt = AV_PIX_FMT_YUV420P;
    video->gop_size = 2 * fps;
    if (format->oformat->flags & AVFMT_GLOBALHEADER) {
        video->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    av_opt_set(video->priv_data, "preset", "veryfast", 0);
    av_opt_set(video->priv_data, "crf", "20", 0);
    check(avcodec_open2(video.get(), h264, nullptr), "cannot open the H.264 encoder");
    check(avcodec_parameters_from_context(videoStream->codecpar, video.get()),
          "video stream parameters");
    videoStream->time_base = video->time_base;

    // Audio: AAC, mono, at the utterance's rate.
    const AVCodec* aacCodec = avcodec_find_encoder(AV_CODEC_ID_AAC);
    if (aacCodec == nullptr) {
        throw std::runtime_error("video export: no AAC encoder in this FFmpeg");
    }
    AVStream* audioStream = avformat_new_stream(format, nullptr);
    CodecContext audio(avcodec_alloc_context3(aacCodec));
    audio->sample_fmt = AV_SAMPLE_FMT_FLTP;
    audio->sample_rate = utterance.sampleRate;
    audio->bit_rate = 96000;
    av_channel_layout_default(&audio->ch_layout, 1);
    audio->time_base = {1, utterance.sampleRate};
    if (format->oformat->flags & AVFMT_GLOBALHEADER) {
        audio->flags |= AV_CODEC_FLAG_GLOBAL_HEADER;
    }
    check(avcodec_open2(audio.get(), aacCodec, nullptr), "cannot open the AAC encoder");
    check(avcodec_parameters_from_context(audioStream->codecpar, audio.get()),
          "audio stream parameters");
    audioStream->time_base = audio->time_base;

    output.open();
    AVDictionary* muxerOptions = nullptr;
    av_dict_set(&muxerOptions, "movflags", "+faststart",
                0);  // the index first: plays while loading
    const int header = avformat_write_header(format, &muxerOptions);
    av_dict_free(&muxerOptions);
    check(header, "cannot write the MP4 header");

    // Frames: the face scaled to fit, letterboxed on its own background colour, then yuv420p.
    const double scale = std::min(static_cast<double>(width) / base.face.width,
                                  static_cast<double>(height) / base.face.height);
    const int fitW = std::max(2, static_cast<int>(base.face.width * scale) & ~1);
    const int fitH = std::max(2, static_cast<int>(base.face.height * scale) & ~1);
    const int offsetX = (width - fitW) / 2;
    const int offsetY = (height - fitH) / 2;
    std::unique_ptr<SwsContext, SwsDeleter> toFit(
        sws_getContext(base.face.width, base.face.height, AV_PIX_FMT_RGBA, fitW, fitH,
                       AV_PIX_FMT_RGBA, SWS_BILINEAR, nullptr, nullptr, nullptr));
    std::unique_ptr<SwsContext, SwsDeleter> toYuv(
        sws_getContext(width, height, AV_PIX_FMT_RGBA, width, height, AV_PIX_FMT_YUV420P,
                       SWS_FAST_BILINEAR, nullptr, nullptr, nullptr));
    if (!toFit || !toYuv) {
        throw std::runtime_error("video export: cannot set up the colour conversion");
    }
    // libswscale's SIMD paths read and write whole vectors past a row's end: aligned strides and a
    // padded tail keep them inside our buffers.
    constexpr int kAlign = 64;
    const auto aligned = [](int bytes) { return (bytes + kAlign - 1) / kAlign * kAlign; };
    const int canvasStrideBytes = aligned(width * 4);
    const int fittedStrideBytes = aligned(fitW * 4);
    std::vector<uint8_t> canvas(static_cast<size_t>(canvasStrideBytes) * height + kAlign);
    Frame yuv(av_frame_alloc());
    yuv->format = AV_PIX_FMT_YUV420P;
    yuv->width = width;
    yuv->height = height;
    check(av_frame_get_buffer(yuv.get(), 0), "frame buffer");

    // Audio frames of the encoder's size, converted from int16 by libswresample.
    SwrContext* swrRaw = nullptr;
    AVChannelLayout mono;
    av_channel_layout_default(&mono, 1);
    check(swr_alloc_set_opts2(&swrRaw, &audio->ch_layout, AV_SAMPLE_FMT_FLTP, utterance.sampleRate,
                              &mono, AV_SAMPLE_FMT_S16, utterance.sampleRate, 0, nullptr),
          "resampler");
    std::unique_ptr<SwrContext, SwrDeleter> swr(swrRaw);
    check(swr_init(swr.get()), "resampler");
    Frame pcm(av_frame_alloc());
    pcm->format = AV_SAMPLE_FMT_FLTP;
    pcm->nb_samples = audio->frame_size > 0 ? audio->frame_size : 1024;
    pcm->sample_rate = utterance.sampleRate;
    check(av_channel_layout_copy(&pcm->ch_layout, &audio->ch_layout), "audio layout");
    check(av_frame_get_buffer(pcm.get(), 0), "audio frame buffer");
    std::unique_ptr<AVPacket, PacketDeleter> packet(av_packet_alloc());

    const long sampleCount = static_cast<long>(utterance.samples.size());
    long audioNext = 0;
    const auto encodeAudioUntil = [&](long untilSample) {
        while (audioNext < sampleCount && audioNext < untilSample) {
            check(av_frame_make_writable(pcm.get()), "audio frame");
            const int n =
                static_cast<int>(std::min<long>(pcm->nb_samples, sampleCount - audioNext));
            std::vector<int16_t> chunk(static_cast<size_t>(pcm->nb_samples),
                                       0);  // the last one padded
            std::memcpy(chunk.data(), utterance.samples.data() + audioNext,
                        static_cast<size_t>(n) * 2);
            const uint8_t* in[] = {reinterpret_cast<const uint8_t*>(chunk.data())};
            check(swr_convert(swr.get(), pcm->data, pcm->nb_samples, in, pcm->nb_samples),
                  "audio conversion");
            pcm->pts = audioNext;
            check(avcodec_send_frame(audio.get(), pcm.get()), "audio encoding");
            drain(audio.get(), audioStream, format, packet.get());
            audioNext += pcm->nb_samples;
        }
    };

    const double durationMs = std::max(track.endMs, utterance.audioMs());
    const long frames = frameCount(durationMs, fps);
    Renderer renderer(base);
    RgbaImage frame;
    std::vector<uint8_t> fitted(static_cast<size_t>(fittedStrideBytes) * fitH + kAlign);
    std::vector<uint8_t> source(
        static_cast<size_t>(aligned(base.face.width * 4)) * base.face.height + kAlign);
    const int sourceStrideBytes = aligned(base.face.width * 4);

    // Only the mouth-and-chin crop changes from frame to frame: scale the whole face once, then
    // per frame only the crop with a margin of unchanged face around it (the mask makes the
    // crop's border the base face, so no seam can show).
    const auto scaleInto = [&](SwsContext* context, const RgbaImage& image, int x0, int y0, int w,
                               int h) {
        for (int y = 0; y < h; ++y) {
            std::memcpy(&source[static_cast<size_t>(y) * sourceStrideBytes], image.at(x0, y0 + y),
                        static_cast<size_t>(w) * 4);
        }
        const uint8_t* sourceRows[] = {source.data()};
        const int sourceStride[] = {sourceStrideBytes};
        uint8_t* fit[] = {fitted.data()};
        const int fitStride[] = {fittedStrideBytes};
        sws_scale(context, sourceRows, sourceStride, 0, h, fit, fitStride);
    };
    const auto paste = [&](int x, int y, int w, int h) {
        for (int row = 0; row < h; ++row) {
            std::memcpy(&canvas[static_cast<size_t>(offsetY + y + row) * canvasStrideBytes +
                                static_cast<size_t>(offsetX + x) * 4],
                        &fitted[static_cast<size_t>(row) * fittedStrideBytes],
                        static_cast<size_t>(w) * 4);
        }
    };
    scaleInto(toFit.get(), base.face, 0, 0, base.face.width, base.face.height);
    paste(0, 0, fitW, fitH);
    // Letterbox with the backdrop itself: each row's edge pixels carried out to the frame's edge,
    // the top and bottom rows up and down, so its gradient continues.
    // The backdrop ends where an edge pixel changes abruptly (a shoulder reaching the image's
    // edge): below that the backdrop's last colour goes on, not a stretched shoulder.
    const auto pixelAt = [&](int x, int y) {
        return &canvas[static_cast<size_t>(y) * canvasStrideBytes + static_cast<size_t>(x) * 4];
    };
    const auto jump = [](const uint8_t* a, const uint8_t* b) {
        return std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2]) > 24;
    };
    int leftFrom = offsetY;
    int rightFrom = offsetY;
    for (int y = offsetY; y < offsetY + fitH; ++y) {
        if (!jump(pixelAt(offsetX, y), pixelAt(offsetX, leftFrom))) {
            leftFrom = y;
        }
        if (!jump(pixelAt(offsetX + fitW - 1, y), pixelAt(offsetX + fitW - 1, rightFrom))) {
            rightFrom = y;
        }
        for (int x = 0; x < offsetX; ++x) {
            std::memcpy(pixelAt(x, y), pixelAt(offsetX, leftFrom), 4);
        }
        for (int x = offsetX + fitW; x < width; ++x) {
            std::memcpy(pixelAt(x, y), pixelAt(offsetX + fitW - 1, rightFrom), 4);
        }
    }
    for (int y = 0; y < height; ++y) {
        const int from = std::clamp(y, offsetY, offsetY + fitH - 1);
        if (from != y) {
            std::memcpy(&canvas[static_cast<size_t>(y) * canvasStrideBytes],
                        &canvas[static_cast<size_t>(from) * canvasStrideBytes],
                        static_cast<size_t>(width) * 4);
        }
    }
    const int margin = 8;
    const int regionX = std::max(0, base.cropX - margin);
    const int regionY = std::max(0, base.cropY - margin);
    const int regionW = std::min(base.face.width, base.cropX + base.cropWidth() + margin) - regionX;
    const int regionH =
        std::min(base.face.height, base.cropY + base.cropHeight() + margin) - regionY;
    const int scaledX = static_cast<int>(std::lround(regionX * scale));
    const int scaledY = static_cast<int>(std::lround(regionY * scale));
    const int scaledW = std::min(fitW - scaledX, static_cast<int>(std::lround(regionW * scale)));
    const int scaledH = std::min(fitH - scaledY, static_cast<int>(std::lround(regionH * scale)));
    std::unique_ptr<SwsContext, SwsDeleter> toFitRegion(
        sws_getContext(regionW, regionH, AV_PIX_FMT_RGBA, scaledW, scaledH, AV_PIX_FMT_RGBA,
                       SWS_BILINEAR, nullptr, nullptr, nullptr));
    if (!toFitRegion) {
        throw std::runtime_error("video export: cannot set up the scaler");
    }
    for (long i = 0; i < frames; ++i) {
        const double t = static_cast<double>(i) * 1000 / fps;
        encodeAudioUntil(
            static_cast<long>(std::ceil((t + 1000.0 / fps) * utterance.sampleRate / 1000)));
        renderer.renderFrame(poseAt(track, base, t), frame);
        scaleInto(toFitRegion.get(), frame, regionX, regionY, regionW, regionH);
        paste(scaledX, scaledY, scaledW, scaledH);
        check(av_frame_make_writable(yuv.get()), "video frame");
        const uint8_t* canvasRows[] = {canvas.data()};
        const int canvasStride[] = {canvasStrideBytes};
        sws_scale(toYuv.get(), canvasRows, canvasStride, 0, height, yuv->data, yuv->linesize);
        yuv->pts = i;
        check(avcodec_send_frame(video.get(), yuv.get()), "video encoding");
        drain(video.get(), videoStream, format, packet.get());
        if (options.progress) {
            options.progress(static_cast<double>(i + 1) / static_cast<double>(frames));
        }
    }
    encodeAudioUntil(sampleCount);
    check(avcodec_send_frame(audio.get(), nullptr), "audio flush");
    drain(audio.get(), audioStream, format, packet.get());
    check(avcodec_send_frame(video.get(), nullptr), "video flush");
    drain(video.get(), videoStream, format, packet.get());
    check(av_write_trailer(format), "cannot finish the MP4 file");
    avio_closep(&format->pb);
    std::filesystem::rename(temporary, out);
    output.commit();
    return {frames, 1000.0 * static_cast<double>(frames) / fps, utterance.audioMs()};
}

}  // namespace rosto::app
