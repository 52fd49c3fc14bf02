# The sync loop: speech played with the face, the audio clock as the master, A/V statistics and
# barge-in. Against the AudioClock and FrameSink interfaces: no device, no codec, no window.
add_library(rosto_playback STATIC
  src/audio_clock.cpp
  src/playback.cpp
  src/speech_in_sync.cpp
)
target_include_directories(rosto_playback PUBLIC include)
target_link_libraries(rosto_playback PUBLIC rosto_synth PRIVATE rosto_warnings)
