# The kiosk's loop: the dialogue engine, speech in a worker thread, the face on the audio clock,
# the screen. It is given its display, audio output and speech; third-party code only through
# the libraries below it.
add_library(rosto_kiosk STATIC src/kiosk.cpp src/kiosk_input.cpp src/kiosk_speech.cpp
                             src/kiosk_screen.cpp src/speech_worker.cpp src/idle_life.cpp
                             src/demo_customer.cpp src/frame_stats.cpp src/session_recording.cpp
                             src/kiosk_config.cpp src/entry.cpp
                             src/controls.cpp src/print_layout.cpp
                             src/kiosk_spoken.cpp src/fleet_figures.cpp
                             src/playing_speech.cpp)
target_include_directories(rosto_kiosk PUBLIC include PRIVATE src)
find_package(Threads REQUIRED)
target_link_libraries(rosto_kiosk PUBLIC rosto_dialogue rosto_synth rosto_playback
                      PRIVATE rosto_warnings rosto_ui rosto_video_export Threads::Threads)
