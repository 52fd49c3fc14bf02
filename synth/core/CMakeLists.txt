# The small base every library stands on: errors that name the file, whole-file reading and
# atomic writing, UTF-8, text helpers, the clock type, the warning sink and the size an image
# file declares. Standard C++ only.
add_library(rosto_core STATIC
  src/error.cpp
  src/text.cpp
  src/utf8.cpp
  src/file_io.cpp
  src/clock.cpp
  src/log.cpp
  src/process.cpp
  src/colour.cpp
  src/image_header.cpp
)
target_include_directories(rosto_core PUBLIC include)
target_link_libraries(rosto_core PRIVATE rosto_warnings)
