# Running as a systemd service: readiness, stopping and the watchdog (libsystemd, linked here and
# nowhere else), and the stop request a SIGTERM makes.
add_library(rosto_service STATIC
  src/systemd.cpp
  src/watchdog.cpp
)
target_include_directories(rosto_service PUBLIC include)
find_package(PkgConfig REQUIRED)
pkg_check_modules(LIBSYSTEMD REQUIRED IMPORTED_TARGET libsystemd)
target_link_libraries(rosto_service PUBLIC rosto_core PRIVATE rosto_warnings PkgConfig::LIBSYSTEMD)
