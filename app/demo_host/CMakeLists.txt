# The reference host, `rosto demo-host`: a script's demo data over HTTP (cpp-httplib, linked
# here and nowhere else), through the host library's JSON messages.
add_library(rosto_demo_host STATIC src/demo_host.cpp)
target_include_directories(rosto_demo_host PUBLIC include)
find_package(PkgConfig REQUIRED)
pkg_check_modules(CPP_HTTPLIB REQUIRED IMPORTED_TARGET cpp-httplib)
target_link_libraries(rosto_demo_host PUBLIC rosto_dialogue rosto_core
                      PRIVATE rosto_warnings rosto_host PkgConfig::CPP_HTTPLIB)
