#pragma once

// FFmpeg's libraries as the export and the screen recorder use them: error checks, owning
// handles, the MP4 muxer, the H.264 and AAC encoders, and the one feed of sound into AAC.

extern "C" {
#include <libavcodec/avcodec.h>
#include <libavformat/avformat.h>
#include <libavutil/channel_layout.h>
#include <libavutil/imgutils.h>
#include <libavutil/log.h>
#include <libavutil/opt.h>
#include <libswresample/swresample.h>
#include <libswscale/swscale.h>
}

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace rosto::video_export::libav {

std::string errorText(int code);
// std::runtime_error "video export: WHAT: the error" for a negative libav result.
void check(int code, const char* what);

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
using Packet = std::unique_ptr<AVPacket, PacketDeleter>;
using Scaler = std::unique_ptr<SwsContext, SwsDeleter>;

// The muxer of the output file (a temporary beside the target, put in place by the caller).
class Muxer {
  public:
    explicit Muxer(const std::filesystem::path& path);
    ~Muxer();
    Muxer(const Muxer&) = delete;
    Muxer& operator=(const Muxer&) = delete;
    AVFormatContext* get() const { return context_; }
    bool wantsGlobalHeader() const { return (context_->oformat->flags & AVFMT_GLOBALHEADER) != 0; }
    void open();
    void finish();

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
    void send(AVFrame* frame, AVFormatContext* format, AVPacket* packet, const char* what);
};

// Video: H.264, yuv420p (what browsers decode), a key frame every two seconds.
// `live`: frames come as they happen (a screen recording): no look-ahead, no B-frames, so the
// encoder keeps no queue of frames and little memory.
Encoder openVideo(Muxer& muxer, int width, int height, int fps, bool live = false);
// Audio: AAC, mono, at `sampleRate`.
Encoder openAudio(Muxer& muxer, int sampleRate);

// Mono int16 sound into the AAC encoder: samples appended as they come, encoded in whole frames
// of the encoder's size (converted by libswresample) as soon as one is complete, the last one
// padded with silence by finish(), which also flushes the encoder.
class AacFeed {
  public:
    AacFeed(Encoder& encoder, int sampleRate, AVFormatContext* format, AVPacket* packet);

    void append(const int16_t* samples, size_t count);
    void finish();
    // The encoder's frame, in samples.
    long frameSize() const { return pcm_->nb_samples; }
    long appended() const { return encoded_ + static_cast<long>(pending_.size()); }

  private:
    void encode(const int16_t* samples);

    Encoder& encoder_;
    AVFormatContext* format_;
    AVPacket* packet_;
    std::unique_ptr<SwrContext, SwrDeleter> swr_;
    Frame pcm_;
    std::vector<int16_t> pending_;  // less than a whole frame
    long encoded_ = 0;
};

}  // namespace rosto::video_export::libav
