# The kiosk's screen. Its layout is plain C++ (computed, testable without a display); the SDL2,
# SDL2_image and SDL2_ttf code will live here too, behind SDL-free headers.
add_library(rosto_ui STATIC src/layout.cpp)
target_include_directories(rosto_ui PUBLIC include)
target_link_libraries(rosto_ui PRIVATE rosto_warnings)
