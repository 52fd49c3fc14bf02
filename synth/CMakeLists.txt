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
  src/manifest.cpp
  src/presenter_voice.cpp
  src/renderer.cpp
  src/expression.cpp
  src/head_motion.cpp
  src/gaze.cpp
  src/simd.cpp
  src/pixel_kernels.cpp
  src/png_io.cpp
)
target_include_directories(rosto_synth PUBLIC include PRIVATE src)
# png_io.cpp is the one adapter to an image file format.
find_package(PNG REQUIRED)
target_link_libraries(rosto_synth PUBLIC rosto_core PRIVATE rosto_warnings PNG::PNG)

# The per-pixel loops are the product's hot path: let the compiler vectorise them fully, but only
# where optimisation is on (a Debug build stays debuggable).
# -fno-math-errno lets the warp grid's square roots vectorise (the kernel's argument is never
# negative, so errno would never be set).
set_source_files_properties(src/renderer.cpp src/pixel_kernels.cpp src/rbf_warp.cpp PROPERTIES
  COMPILE_OPTIONS "$<$<NOT:$<CONFIG:Debug>>:-O3>;-fno-math-errno")
# Frames are the same on every machine: no fused multiply-add where a compiler would choose to
# contract one (GCC does by default on ARM), since it rounds differently from a multiply and an add.
target_compile_options(rosto_synth PRIVATE -ffp-contract=off)

# The SIMD paths (SSE2, and AVX2 chosen at run time) on x86-64; ROSTO_SIMD is the top-level switch.
if(ROSTO_SIMD AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  target_compile_definitions(rosto_synth PUBLIC ROSTO_X86_SIMD)
endif()
