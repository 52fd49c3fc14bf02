# Pure C++: phonetics, timeline, image base, renderer. Standard library only.
add_library(rosto_synth
  src/error.cpp
  src/text.cpp
  src/phonetic_tables.cpp
  src/transcription.cpp
  src/textgrid.cpp
  src/viseme_track.cpp
)
target_include_directories(rosto_synth PUBLIC include PRIVATE src)
target_link_libraries(rosto_synth PRIVATE rosto_warnings)
