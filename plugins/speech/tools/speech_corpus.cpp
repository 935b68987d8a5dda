// speech_corpus: synthesises a vocabulary (and the words outside it that a recogniser must
// reject) in many espeak-ng voices as 8 kHz `<label>__<voice>.wav` files.
//
//   speech_corpus --out DIR --vocabulary words|phrases|commands
//                 [--accents en-gb,en-us,...] [--variants m1,f2,...]
//
// Each accent and variant pair is one voice; its speed and pitch vary with the pair so that
// the corpus also spans speaking rates and pitches.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <filesystem>
#include <microphone/resampler.hpp>

#include "speech/corpus.hpp"
#include "speech/espeak_synthesiser.hpp"
#include "speech/vocabulary.hpp"

namespace {

using cubsim::speech::CorpusVoice;

std::vector<CorpusVoice> voices(const std::vector<std::string>& accents,
                                const std::vector<std::string>& variants) {
  const int speeds[] = {140, 160, 180, 150, 170};
  const int pitches[] = {40, 55, 70, 50, 35, 60, 45};
  std::vector<CorpusVoice> out;
  size_t n = 0;
  for (const auto& accent : accents)
    for (const auto& variant : variants) {
      out.push_back({accent, variant, speeds[n % 5], pitches[n % 7]});
      ++n;
    }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Synthesises a speech corpus of <label>__<voice>.wav files at 8 kHz");
  std::filesystem::path out;
  std::string vocabulary_name = "words";
  std::vector<std::string> accents = {"en-gb",          "en-us",      "en-gb-scotland",
                                      "en-gb-x-gbclan", "en-gb-x-rp", "en-gb-x-gbcwmd",
                                      "en-029"};
  std::vector<std::string> variants = {"m1", "m2", "m3", "m4", "m5", "m6",
                                       "m7", "f1", "f2", "f3", "f4"};
  int sample_rate = 8000;
  app.add_option("--out", out, "folder for the WAV files")->required();
  app.add_option("--vocabulary", vocabulary_name, "words, phrases or commands");
  app.add_option("--accents", accents, "espeak-ng voices")->delimiter(',');
  app.add_option("--variants", variants, "espeak-ng variants (m1..m7, f1..f4)")->delimiter(',');
  app.add_option("--sample-rate", sample_rate, "Hz");
  CLI11_PARSE(app, argc, argv);
  try {
    const cubsim::speech::Vocabulary vocabulary = cubsim::speech::vocabulary(vocabulary_name);
    std::filesystem::create_directories(out);
    cubsim::speech::EspeakSynthesiser synthesiser;
    std::vector<std::string> labels = vocabulary.labels;
    labels.insert(labels.end(), vocabulary.out_of_vocabulary.begin(),
                  vocabulary.out_of_vocabulary.end());
    long written = 0;
    for (const CorpusVoice& voice : voices(accents, variants))
      for (const std::string& label : labels) {
        auto clip = cubsim::audio::resample(synthesiser.say(label, voice), sample_rate);
        // espeak-ng trims its output; a recording has quiet before and after the word.
        const std::vector<float> quiet(static_cast<size_t>(sample_rate * 0.3), 0.0f);
        clip.samples.insert(clip.samples.begin(), quiet.begin(), quiet.end());
        clip.samples.insert(clip.samples.end(), quiet.begin(), quiet.end());
        cubsim::audio::write_clip(out / cubsim::speech::corpus_file_name(label, voice), clip);
        ++written;
      }
    std::printf("%ld utterances of %zu labels (%zu in the vocabulary) in %s\n", written,
                labels.size(), vocabulary.labels.size(), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speech_corpus: %s\n", e.what());
    return 1;
  }
}
