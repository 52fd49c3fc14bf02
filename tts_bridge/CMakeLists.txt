# Speech sources behind synth's SpeechSource interface: eSpeak NG, recorded WAV + phone timing,
# and the pt-BR text normalisation done before synthesis.
add_library(rosto_tts_bridge
  src/espeak_phonemes.cpp
  src/espeak_speech.cpp
  src/normalize.cpp
  src/wav.cpp
  src/recorded_speech.cpp
)
target_include_directories(rosto_tts_bridge PUBLIC include)
find_library(ESPEAK_NG_LIBRARY NAMES espeak-ng REQUIRED)
find_path(ESPEAK_NG_INCLUDE_DIR espeak-ng/speak_lib.h REQUIRED)
target_include_directories(rosto_tts_bridge PRIVATE ${ESPEAK_NG_INCLUDE_DIR})
target_link_libraries(rosto_tts_bridge PUBLIC rosto_synth PRIVATE rosto_warnings ${ESPEAK_NG_LIBRARY})
