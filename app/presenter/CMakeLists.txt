# The built-in presenter, drawn with Cairo (linked here and nowhere else): the face for any
# articulatory posture at any size, the posture table, the image base made from them, and the
# contact sheet of a base.
add_library(rosto_presenter STATIC
  src/cairo_image.cpp
  src/face_drawing.cpp
  src/mouth_drawing.cpp
  src/paint.cpp
  src/postures.cpp
  src/presenter.cpp
  src/fidelity.cpp
  src/contact_sheet.cpp
)
target_include_directories(rosto_presenter PUBLIC include PRIVATE src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(rosto_presenter PUBLIC rosto_synth PRIVATE rosto_warnings PkgConfig::CAIRO)
