// Text to speech with the espeak-ng library, in-process: one process start and voice load per
// corpus instead of one per file, which makes generating thousands of utterances quick.
#ifndef CUBSIM_SPEECH_ESPEAK_SYNTHESISER_HPP
#define CUBSIM_SPEECH_ESPEAK_SYNTHESISER_HPP

#include <filesystem>
#include <microphone/wav_file.hpp>
#include <string>
#include <vector>

#include "speech/corpus.hpp"
#include "speech/phoneme_alignment.hpp"

namespace cubsim::speech {

// A clip and the phonemes espeak-ng said in it, in seconds from the clip's start.
struct AlignedClip {
  audio::Clip clip;
  PhonemeAlignment phonemes;
};

class EspeakSynthesiser {
 public:
  EspeakSynthesiser();  // throws when espeak-ng or its data cannot be initialised
  ~EspeakSynthesiser();
  EspeakSynthesiser(const EspeakSynthesiser&) = delete;
  EspeakSynthesiser& operator=(const EspeakSynthesiser&) = delete;

  // Throws naming the voice when espeak-ng does not know its accent or variant (variants by
  // their file names: m1..m8, f1..f5, adam, Alex, klatt, steph, ...). A mixed accent P~R
  // (corpus.hpp) is said with P's phoneme table and the rest of R's voice file. Text within
  // [[ ]] is said as espeak-ng phonemes ("[[tr'i:n]]").
  audio::Clip say(const std::string& text, const CorpusVoice& voice);
  // The same, with when espeak-ng said each phoneme (its mnemonics, as `espeak-ng -x` writes).
  AlignedClip say_aligned(const std::string& text, const CorpusVoice& voice);

 private:
  std::string mixed_voice_file(const std::string& accent);

  int sample_rate_ = 0;
  std::vector<std::string> variants_;
  std::filesystem::path mixed_folder_;      // the mixed accents' voice files, removed at the end
  std::vector<std::string> mixed_accents_;  // written there, each by its index
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_ESPEAK_SYNTHESISER_HPP
