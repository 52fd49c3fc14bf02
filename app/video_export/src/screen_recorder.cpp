// The screen and its sound as they happen (the kiosk's --record): frames and sound queued to a
// thread of the recorder's own, converted, encoded and written in order.

#include <algorithm>
#include <condition_variable>
#include <cstring>
#include <deque>
#include <mutex>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "libav.hpp"
#include "rosto/core/file_io.hpp"
#include "rosto/core/frame_rate.hpp"
#include "rosto/video_export/video_export.hpp"

namespace rosto::video_export {

using namespace libav;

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
        if (!toYuv) {
            throw std::runtime_error("video export: cannot set up the colour conversion");
        }
        yuv.reset(av_frame_alloc());
        yuv->format = AV_PIX_FMT_YUV420P;
        yuv->width = width;
        yuv->height = height;
        check(av_frame_get_buffer(yuv.get(), 0), "frame buffer");
        packet.reset(av_packet_alloc());
        feed.emplace(audio, sampleRate, muxer.get(), packet.get());
        worker = std::thread([this] { work(); });
    }

    core::AtomicFile file;
    Muxer muxer;
    Encoder video, audio;
    int screenWidth, screenHeight, width = 0, height = 0, fps, sampleRate;
    Scaler toYuv;
    Frame yuv;
    Packet packet;
    std::optional<AacFeed> feed;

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
                    feed->append(job.sound.data(), job.sound.size());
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
    long audioAdded = 0;
    bool finished = false;
};

ScreenRecorder::ScreenRecorder(const std::filesystem::path& out, int screenWidth, int screenHeight,
                               int sampleRate, int fps, int maxSide) {
    av_log_set_level(AV_LOG_ERROR);
    if (screenWidth < 16 || screenHeight < 16 || screenWidth > 7680 || screenHeight > 4320 ||
        sampleRate < 8000 || sampleRate > 192000 || !core::validFps(fps) || maxSide < 16) {
        throw std::invalid_argument(
            "screen recorder: expected a screen from 16x16 to 7680x4320, 8-192 kHz audio and " +
            std::to_string(core::kMinFps) + "-" + std::to_string(core::kMaxFps) + " fps");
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
    m.feed->finish();
    m.video.send(nullptr, m.muxer.get(), m.packet.get(), "video flush");
    m.muxer.finish();
    m.file.commit();
    return {m.frames, 1000.0 * static_cast<double>(m.frames) / m.fps,
            1000.0 * static_cast<double>(m.audioAdded) / m.sampleRate};
}

}  // namespace rosto::video_export
