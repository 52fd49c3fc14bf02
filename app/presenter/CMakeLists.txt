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
# A digest of the drawing's own code: a presenter drawn and kept by an older build (the kiosk's
# cache) is not taken for this one's when only the code changed. Editing a file reconfigures.
file(GLOB presenter_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/src/*.hpp)
set(presenter_code "")
foreach(f IN LISTS presenter_sources)
  file(READ ${f} text)
  string(APPEND presenter_code "${text}")
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${presenter_sources})
string(SHA256 presenter_digest "${presenter_code}")
string(SUBSTRING "${presenter_digest}" 0 16 ROSTO_PRESENTER_DRAWING)
configure_file(include/rosto/presenter/drawing.hpp.in
               ${CMAKE_CURRENT_BINARY_DIR}/generated/rosto/presenter/drawing.hpp @ONLY)
target_include_directories(rosto_presenter PUBLIC include ${CMAKE_CURRENT_BINARY_DIR}/generated
                           PRIVATE src)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
target_link_libraries(rosto_presenter PUBLIC rosto_synth PRIVATE rosto_warnings PkgConfig::CAIRO)
