#include "libav.hpp"

#include <algorithm>
#include <stdexcept>

namespace rosto::video_export::libav {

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

Muxer::Muxer(const std::filesystem::path& path) : path_(path) {
    check(avformat_alloc_output_context2(&context_, nullptr, "mp4", path.c_str()),
          "cannot create an MP4 muxer");
}

Muxer::~Muxer() {
    if (opened_) {
        avio_closep(&context_->pb);
    }
    avformat_free_context(context_);
}

void Muxer::open() {
    check(avio_open(&context_->pb, path_.c_str(), AVIO_FLAG_WRITE),
          ("cannot open " + path_.string()).c_str());
    opened_ = true;
    AVDictionary* options = nullptr;
    av_dict_set(&options, "movflags", "+faststart", 0);  // the index first: plays while loading
    const int header = avformat_write_header(context_, &options);
    av_dict_free(&options);
    check(header, "cannot write the MP4 header");
}

void Muxer::finish() {
    check(av_write_trailer(context_), "cannot finish the MP4 file");
    opened_ = false;
    check(avio_closep(&context_->pb), "cannot finish the MP4 file");
}

void Encoder::send(AVFrame* frame, AVFormatContext* format, AVPacket* packet, const char* what) {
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

namespace {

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

}  // namespace

Encoder openVideo(Muxer& muxer, int width, int height, int fps, bool live) {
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

AacFeed::AacFeed(Encoder& encoder, int sampleRate, AVFormatContext* format, AVPacket* packet)
    : encoder_(encoder), format_(format), packet_(packet) {
    AVCodecContext* audio = encoder.codec.get();
    SwrContext* raw = nullptr;
    AVChannelLayout mono;
    av_channel_layout_default(&mono, 1);
    check(swr_alloc_set_opts2(&raw, &audio->ch_layout, AV_SAMPLE_FMT_FLTP, sampleRate, &mono,
                              AV_SAMPLE_FMT_S16, sampleRate, 0, nullptr),
          "resampler");
    swr_.reset(raw);
    check(swr_init(swr_.get()), "resampler");
    pcm_.reset(av_frame_alloc());
    pcm_->format = AV_SAMPLE_FMT_FLTP;
    pcm_->nb_samples = audio->frame_size > 0 ? audio->frame_size : 1024;
    pcm_->sample_rate = sampleRate;
    check(av_channel_layout_copy(&pcm_->ch_layout, &audio->ch_layout), "audio layout");
    check(av_frame_get_buffer(pcm_.get(), 0), "audio frame buffer");
}

void AacFeed::encode(const int16_t* samples) {
    check(av_frame_make_writable(pcm_.get()), "audio frame");
    const uint8_t* in[] = {reinterpret_cast<const uint8_t*>(samples)};
    check(swr_convert(swr_.get(), pcm_->data, pcm_->nb_samples, in, pcm_->nb_samples),
          "audio conversion");
    pcm_->pts = encoded_;
    encoder_.send(pcm_.get(), format_, packet_, "audio encoding");
    encoded_ += pcm_->nb_samples;
}

void AacFeed::append(const int16_t* samples, size_t count) {
    const size_t frame = static_cast<size_t>(pcm_->nb_samples);
    size_t used = 0;
    if (!pending_.empty()) {  // complete the frame begun before
        used = std::min(count, frame - pending_.size());
        pending_.insert(pending_.end(), samples, samples + used);
        if (pending_.size() < frame) {
            return;
        }
        encode(pending_.data());
        pending_.clear();
    }
    for (; count - used >= frame; used += frame) {
        encode(samples + used);
    }
    pending_.assign(samples + used, samples + count);
}

void AacFeed::finish() {
    if (!pending_.empty()) {
        pending_.resize(static_cast<size_t>(pcm_->nb_samples), 0);  // the last one padded
        encode(pending_.data());
        pending_.clear();
    }
    encoder_.send(nullptr, format_, packet_, "audio flush");
}

}  // namespace rosto::video_export::libav
