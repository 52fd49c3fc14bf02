# Fails when any C++ source of the project differs from what clang-format would write. The
# formatting is that of the clang-format the style was written for (Debian 12's, 14): another
# version formats differently, so with it the check is skipped, saying so.
set(ROSTO_CLANG_FORMAT_VERSION 14)
execute_process(COMMAND ${CLANG_FORMAT} --version OUTPUT_VARIABLE version)
if(NOT version MATCHES "version ${ROSTO_CLANG_FORMAT_VERSION}\\.")
  message("SKIPPED: ${CLANG_FORMAT} is not clang-format ${ROSTO_CLANG_FORMAT_VERSION} (${version})")
  return()
endif()
file(GLOB_RECURSE sources
  ${ROOT}/app/*.cpp ${ROOT}/app/*.hpp ${ROOT}/synth/*.cpp ${ROOT}/synth/*.hpp
  ${ROOT}/tts_bridge/*.cpp ${ROOT}/tts_bridge/*.hpp ${ROOT}/ui/*.cpp ${ROOT}/ui/*.hpp
  ${ROOT}/tests/*.cpp ${ROOT}/tests/*.hpp ${ROOT}/bench/*.cpp ${ROOT}/tools/*.cpp)
execute_process(COMMAND ${CLANG_FORMAT} --dry-run --Werror --style=file ${sources}
                RESULT_VARIABLE result ERROR_VARIABLE errors)
if(NOT result EQUAL 0)
  message(FATAL_ERROR "clang-format: sources are not formatted (run tools/format.sh):\n${errors}")
endif()
