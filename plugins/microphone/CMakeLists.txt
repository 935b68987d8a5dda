# Microphone: WAV files (libsndfile) resampled to the speech rate (libsamplerate) and published
# in fixed blocks. The file and resampling code is a static library that the speech tools share.
find_package(PkgConfig REQUIRED)
pkg_check_modules(SNDFILE REQUIRED IMPORTED_TARGET sndfile)
pkg_check_modules(SAMPLERATE REQUIRED IMPORTED_TARGET samplerate)

add_library(cubsim_audio_io STATIC
  src/wav_file.cpp
  src/resampler.cpp
  src/utterance_schedule.cpp)
target_include_directories(cubsim_audio_io PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cubsim_audio_io PRIVATE PkgConfig::SNDFILE PkgConfig::SAMPLERATE)
target_compile_features(cubsim_audio_io PUBLIC cxx_std_20)
set_target_properties(cubsim_audio_io PROPERTIES POSITION_INDEPENDENT_CODE ON)

cubsim_add_plugin(microphone src/microphone_plugin.cpp)
# The speech plugin's espeak-ng synthesiser speaks the `say` cues.
target_link_libraries(microphone PRIVATE cubsim_audio_io cubsim_speech_synthesis)
