# An utterance and its face as MP4 (H.264 + AAC) through FFmpeg's libraries, linked here and
# nowhere else.
add_library(rosto_video_export STATIC src/libav.cpp src/utterance_export.cpp src/screen_recorder.cpp)
target_include_directories(rosto_video_export PUBLIC include)
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFMPEG REQUIRED IMPORTED_TARGET libavformat libavcodec libavutil libswscale
                  libswresample)
target_link_libraries(rosto_video_export PUBLIC rosto_synth PRIVATE rosto_warnings
                                                                  PkgConfig::FFMPEG)
