# Speech sources behind synth's SpeechSource interface. rosto_tts_bridge itself has no speech
# engine: the pt-BR text normalisation done before synthesis, WAV files, recorded speech with its
# timing. The eSpeak NG engine is the library in espeak/.
add_library(rosto_tts_bridge STATIC
  src/normalize.cpp
  src/normalizer_rules.cpp
  src/normalizer_words.cpp
  src/wav.cpp
  src/recorded_speech.cpp
)
target_include_directories(rosto_tts_bridge PUBLIC include)
target_link_libraries(rosto_tts_bridge PUBLIC rosto_synth PRIVATE rosto_warnings)

add_subdirectory(espeak)
