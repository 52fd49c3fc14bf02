# The command-line front end as a library, so tests can drive it without spawning processes.
add_library(rosto_app STATIC
  cli.cpp
  config_paths.cpp
)
target_include_directories(rosto_app PUBLIC .)
target_link_libraries(rosto_app PUBLIC rosto_synth PRIVATE rosto_warnings)

add_executable(rosto main.cpp)
target_link_libraries(rosto PRIVATE rosto_app rosto_warnings)
