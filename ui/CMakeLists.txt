# The kiosk's screen: its layout (plain C++, testable without a display) and the one file that
# speaks SDL2, SDL2_image and SDL2_ttf (linked here and nowhere else), behind SDL-free headers.
add_library(rosto_ui STATIC src/layout.cpp src/sdl_display.cpp)
target_include_directories(rosto_ui PUBLIC include)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2 SDL2_image SDL2_ttf)
target_link_libraries(rosto_ui PUBLIC rosto_synth PRIVATE rosto_warnings PkgConfig::SDL2)
