# The kiosk's screen and the product's photo reader: the layout (plain C++, testable without a
# display), the files that draw with SDL2 and SDL2_ttf (sdl_display, sdl_keys, sdl_support), and
# the one that decodes photos with SDL2_image and reads their EXIF orientation with libexif —
# every one of these libraries linked here and nowhere else, behind SDL-free headers.
add_library(rosto_ui STATIC src/keys.cpp src/layout.cpp src/sdl_display.cpp src/sdl_keys.cpp
                             src/photo_loader.cpp)
target_include_directories(rosto_ui PUBLIC include)
find_package(PkgConfig REQUIRED)
pkg_check_modules(SDL2 REQUIRED IMPORTED_TARGET sdl2 SDL2_image SDL2_ttf)
pkg_check_modules(EXIF REQUIRED IMPORTED_TARGET libexif)
target_link_libraries(rosto_ui PUBLIC rosto_synth PRIVATE rosto_warnings PkgConfig::SDL2
                                                         PkgConfig::EXIF)
