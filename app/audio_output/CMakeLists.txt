# Audio output on the default PortAudio device (linked here and nowhere else), as an AudioClock
# of the sync loop; falls back to the wall clock without a device.
add_library(rosto_audio_output STATIC src/portaudio_player.cpp)
target_include_directories(rosto_audio_output PUBLIC include)
find_package(PkgConfig REQUIRED)
pkg_check_modules(PORTAUDIO REQUIRED IMPORTED_TARGET portaudio-2.0)
target_link_libraries(rosto_audio_output PUBLIC rosto_playback
                      PRIVATE rosto_warnings PkgConfig::PORTAUDIO ${CMAKE_DL_LIBS})
