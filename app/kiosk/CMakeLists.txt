# The kiosk's loop: the dialogue engine, speech in a worker thread, the face on the audio clock,
# the screen. Third-party code only through the libraries below it.
add_library(rosto_kiosk STATIC src/kiosk.cpp)
target_include_directories(rosto_kiosk PUBLIC include)
find_package(Threads REQUIRED)
target_link_libraries(rosto_kiosk PUBLIC rosto_dialogue rosto_synth
                      PRIVATE rosto_warnings rosto_ui rosto_audio_output Threads::Threads)
