# Speech (thesis section 6.4): FFT -> SOM -> RNNPB. The model, training and evaluation are a
# static library that the plugins, the corpus and training tools and the tests share.
find_package(PkgConfig REQUIRED)
pkg_check_modules(FFTW REQUIRED IMPORTED_TARGET fftw3)
find_package(OpenCV REQUIRED core imgproc imgcodecs)
find_library(ESPEAK_NG_LIBRARY espeak-ng REQUIRED)
find_path(ESPEAK_NG_INCLUDE_DIR espeak-ng/speak_lib.h REQUIRED)

add_library(cubsim_speech_core STATIC
  src/corpus.cpp
  src/mixed_feedback.cpp
  src/near_words.cpp
  src/text_file.cpp
  src/phoneme_alignment.cpp
  src/spectral_bands.cpp
  src/spectrum.cpp
  src/spoken_cue.cpp
  src/speech_evaluation.cpp
  src/speech_model.cpp
  src/speech_trainer.cpp
  src/fraction_interval.cpp
  src/rejection_verifier.cpp
  src/template_projection.cpp
  src/terminal_progress.cpp
  src/training_plot.cpp
  src/trajectory_templates.cpp
  src/utterance_features.cpp
  src/utterance_segmenter.cpp
  src/vocabulary.cpp)
target_include_directories(cubsim_speech_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(cubsim_speech_core PUBLIC cubsim_nnkit cubsim_audio_io
                      PRIVATE PkgConfig::FFTW ${OpenCV_LIBS})
target_include_directories(cubsim_speech_core SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})
set_target_properties(cubsim_speech_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The synthesiser is only needed to make corpora, not to hear them.
add_library(cubsim_speech_synthesis STATIC src/espeak_synthesiser.cpp)
target_include_directories(cubsim_speech_synthesis SYSTEM PRIVATE ${ESPEAK_NG_INCLUDE_DIR})
target_link_libraries(cubsim_speech_synthesis PUBLIC cubsim_speech_core PRIVATE ${ESPEAK_NG_LIBRARY})
set_target_properties(cubsim_speech_synthesis PROPERTIES POSITION_INDEPENDENT_CODE ON)

add_executable(speech_corpus tools/speech_corpus.cpp)
target_link_libraries(speech_corpus PRIVATE cubsim_speech_synthesis CLI11::CLI11)
add_executable(speech_train tools/speech_train.cpp)
target_link_libraries(speech_train PRIVATE cubsim_speech_core CLI11::CLI11)

cubsim_add_plugin(speech src/speech_plugin.cpp)
target_link_libraries(speech PRIVATE cubsim_speech_core)
cubsim_add_plugin(speech_eval src/speech_eval_plugin.cpp)
target_link_libraries(speech_eval PRIVATE cubsim_speech_core)
