// Text the microphone speaks at a given time, so that worlds need no WAV files:
//   say="2.0|en-gb+m3|drop blue cube into basket; 9.0|en-us+f2-s150-p60|reach red ball"
// Cues are separated by ';', each is TIME|VOICE|TEXT. VOICE is an espeak-ng voice with its
// variant (ACCENT+VARIANT, speed 160 words per minute and pitch 50) or a corpus voice name
// ACCENT+VARIANT-sSPEED-pPITCH.
#ifndef CUBSIM_SPEECH_SPOKEN_CUE_HPP
#define CUBSIM_SPEECH_SPOKEN_CUE_HPP

#include <string>
#include <vector>

#include "speech/corpus.hpp"

namespace cubsim::speech {

struct SpokenCue {
  double start_time = 0;  // seconds of simulation time
  CorpusVoice voice;
  std::string text;
};

// Throws std::invalid_argument quoting the faulty cue and showing the expected form. An empty
// or blank `say` gives no cue.
std::vector<SpokenCue> parse_spoken_cues(const std::string& say);

// ACCENT+VARIANT or ACCENT+VARIANT-sSPEED-pPITCH; throws std::invalid_argument quoting it.
CorpusVoice parse_spoken_voice(const std::string& name);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_SPOKEN_CUE_HPP
