#pragma once

#include "rosto/synth/image.hpp"

namespace rosto::playback {

// Where the sync loop's frames go the moment they are due on screen: a window's streaming
// texture, a recorder, a test. The image is the mouth region (the crop of the image base).
class FrameSink {
  public:
    virtual ~FrameSink() = default;
    virtual void present(const synth::RgbaImage& mouth) = 0;
};

}  // namespace rosto::playback
