# Scripted dialogues: the YAML script language (yaml-cpp, linked here and nowhere else), its
# validator, and the deterministic engine the kiosk and `rosto dialogue` drive. No SDL, no audio,
# no clock of its own.
add_library(rosto_dialogue STATIC
  src/script_loader.cpp
  src/node_reader.cpp src/host_data_reader.cpp
  src/validator.cpp src/filled_slots.cpp src/host_checks.cpp
  src/placeholders.cpp
  src/format.cpp
  src/engine.cpp src/engine_call.cpp src/engine_time.cpp src/reply.cpp src/input.cpp src/input_kind.cpp src/mood.cpp
  src/dot.cpp
  src/session.cpp
  src/secret.cpp src/host.cpp
  src/wording.cpp
)
target_include_directories(rosto_dialogue PUBLIC include PRIVATE src)
find_package(yaml-cpp REQUIRED)
target_link_libraries(rosto_dialogue PUBLIC rosto_core PRIVATE rosto_warnings yaml-cpp)
