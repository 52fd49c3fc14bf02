# Pure C++: phonetics, timeline, image base, renderer. Standard library only, except libpng
# behind src/png_io.cpp.
add_library(rosto_synth
  src/error.cpp
  src/text.cpp
  src/phonetic_tables.cpp
  src/transcription.cpp
  src/textgrid.cpp
  src/viseme_track.cpp
  src/rbf_warp.cpp
  src/mask.cpp
  src/image_base.cpp
  src/renderer.cpp
  src/png_io.cpp
)
target_include_directories(rosto_synth PUBLIC include PRIVATE src)
# png_io.cpp is the one adapter to an image file format.
find_package(PNG REQUIRED)
target_link_libraries(rosto_synth PRIVATE rosto_warnings PNG::PNG)

# The per-pixel loops are the product's hot path: let the compiler vectorise them fully.
set_source_files_properties(src/renderer.cpp PROPERTIES COMPILE_OPTIONS "-O3")
