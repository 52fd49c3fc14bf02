cmake_minimum_required(VERSION 3.25)
# The version is written here once; the program reads it from a generated header.
project(rosto VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

# A user's build never fails on a warning (another compiler may warn where ours did not); CI and
# developers turn ROSTO_WERROR on.
option(ROSTO_WERROR "Treat compiler warnings as errors (CI, developers)" OFF)
option(ROSTO_BUILD_TESTS "Build the GoogleTest suites and the benchmarks" ON)
# The renderer's SSE2 and AVX2 paths (x86-64). OFF builds the scalar path alone and, on x86, tells
# the compiler there is no SSE2 either: how the product builds and runs on a CPU without it.
option(ROSTO_SIMD "Build the renderer's SIMD paths" ON)
if(NOT ROSTO_SIMD AND CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  # x87 arithmetic keeps 80 bits until a value is stored; -ffloat-store rounds every named
  # value to double as SSE2 does, so the vectorised and the pointwise warp give the same bits.
  add_compile_options(-mno-sse2 -ffloat-store)
endif()

# One interface target carries the project's warning policy so every library gets the same flags.
add_library(rosto_warnings INTERFACE)
target_compile_options(rosto_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion
                                                -Wno-sign-conversion)
# GCC 12 warns -Wrestrict on std::string's operator+ with a literal when it inlines at -O3 (a
# false positive in libstdc++'s own code, fixed in later GCC): off for GCC before 13 only.
target_compile_options(rosto_warnings INTERFACE
  $<$<AND:$<CXX_COMPILER_ID:GNU>,$<VERSION_LESS:$<CXX_COMPILER_VERSION>,13>>:-Wno-restrict>)
if(ROSTO_WERROR)
  target_compile_options(rosto_warnings INTERFACE -Werror)
endif()

# Sanitizer builds for developers and CI, e.g. -DROSTO_SANITIZE=address,undefined: undefined
# behaviour stops the test (no recovery). Third-party libraries' own leaks are suppressed with
# the justified entries of tools/lsan.supp (LSAN_OPTIONS=suppressions=...).
set(ROSTO_SANITIZE "" CACHE STRING "Sanitizers to build with, e.g. address,undefined")
if(ROSTO_SANITIZE)
  add_compile_options(-fsanitize=${ROSTO_SANITIZE} -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=${ROSTO_SANITIZE})
  # GCC 12 reports -Wmaybe-uninitialized inside libstdc++'s <regex> and <functional> once ASan
  # instruments them (false positives in library code, seen in tools/sanitize.sh with -Werror);
  # the normal build keeps the warning.
  add_compile_options($<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
endif()
# The libFuzzer harnesses of tests/fuzz (clang): every library instrumented for coverage.
option(ROSTO_FUZZ "Build the libFuzzer harnesses (clang; use with ROSTO_SANITIZE)" OFF)
if(ROSTO_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()

add_subdirectory(synth)
add_subdirectory(tts_bridge)
add_subdirectory(ui)
add_subdirectory(app)
include(tools/packaging/packaging.cmake)

if(ROSTO_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
if(ROSTO_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)  # uses the tests' synthetic image base
endif()
