# The small shared base (rosto_core) and the face synthesiser (rosto_synth).
add_subdirectory(core)

# Pure C++, deterministic: phonetics, transcriptions, viseme track, image base, renderer, and the
# speech-source interface. Standard library only, except libpng behind src/png_io.cpp.
add_library(rosto_synth STATIC
  src/phone_symbol.cpp
  src/phonetic_tables.cpp
  src/transcription.cpp
  src/textgrid.cpp
  src/viseme_track.cpp
  src/rbf_warp.cpp
  src/resample.cpp
  src/mask.cpp
  src/image_base.cpp
  src/renderer.cpp
  src/png_io.cpp
)
target_include_directories(rosto_synth PUBLIC include PRIVATE src)
# png_io.cpp is the one adapter to an image file format.
find_package(PNG REQUIRED)
target_link_libraries(rosto_synth PUBLIC rosto_core PRIVATE rosto_warnings PNG::PNG)

# The per-pixel loops are the product's hot path: let the compiler vectorise them fully, but only
# where optimisation is on (a Debug build stays debuggable).
set_source_files_properties(src/renderer.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>")
