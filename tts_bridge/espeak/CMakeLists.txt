# eSpeak NG in-process (libespeak-ng, linked here and nowhere else) and the mapping of its
# phoneme mnemonics onto the IPA phones of the phonetic tables.
add_library(rosto_espeak STATIC
  src/espeak_phonemes.cpp
  src/espeak_speech.cpp
  src/voice_settings.cpp
)
target_include_directories(rosto_espeak PUBLIC include)
find_library(ESPEAK_NG_LIBRARY NAMES espeak-ng REQUIRED)
find_path(ESPEAK_NG_INCLUDE_DIR espeak-ng/speak_lib.h REQUIRED)
target_include_directories(rosto_espeak PRIVATE ${ESPEAK_NG_INCLUDE_DIR})
target_link_libraries(rosto_espeak PUBLIC rosto_tts_bridge PRIVATE rosto_warnings
                                                                  ${ESPEAK_NG_LIBRARY})
