# The terminal's host: the JSON messages (nlohmann-json) and the HTTP client (libcurl), both
# linked here and nowhere else, behind the dialogue's Host interface.
add_library(rosto_host STATIC src/host_protocol.cpp src/http_host.cpp src/curl_memory.cpp)
target_include_directories(rosto_host PUBLIC include)
find_package(CURL REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Threads REQUIRED)
target_link_libraries(rosto_host PUBLIC rosto_dialogue rosto_core
                      PRIVATE rosto_warnings CURL::libcurl nlohmann_json::nlohmann_json
                              Threads::Threads)
