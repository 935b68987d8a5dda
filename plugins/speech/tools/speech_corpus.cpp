// speech_corpus: synthesises a vocabulary (and the words outside it that a recogniser must
// reject) in many espeak-ng voices as 8 kHz `<label>__<voice>.wav` files.
//
//   speech_corpus --out DIR --vocabulary words|phrases|commands
//                 [--accents en-gb,en-us,...] [--variants m1,f2,adam,klatt,...]
//                 [--renditions N --held-out-accents A,.. --held-out-variants V,..]
//                 [--fillers 1] [--mix-accents A,B,.. --variants-per-mix K] [--near-words K]
//
// Each accent and variant pair is one voice; its speed and pitch vary with the pair so that
// the corpus also spans speaking rates and pitches. `--renditions N` says the vocabulary's
// words in N speeds and pitches of every voice that is not held out (more training material
// per training voice); the first rendition is the one above, so held-out voices and a corpus
// of one rendition are unchanged. `--fillers 1` adds the vocabulary's fillers (words a
// recogniser compares an utterance with to reject it) in the first rendition of every voice
// that is not held out (by default the evaluation's held-out accents and variants).
// `--mix-accents` says instead every mixed accent P~R of two of those accents (the sounds of P,
// the habits of R: corpus.hpp), each in K of the variants in turn: more accents for the
// templates to hear, made of the training accents alone. Mixed voices say the vocabulary (and
// the fillers), never the words to reject: no validation fold hears them. Files already there
// are kept, so a corpus can be extended. Beside each WAV file goes `<label>__<voice>.phonemes`,
// when espeak-ng said which phoneme (phoneme_alignment.hpp); a WAV file without one is said
// again. `--near-words K` adds K near words of each word (near_words.hpp) to the fillers, their
// phonemes kept in the corpus's near_words.txt.
#include <CLI/CLI.hpp>
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <microphone/resampler.hpp>
#include <stdexcept>
#include <string>
#include <utility>

#include "speech/corpus.hpp"
#include "speech/espeak_synthesiser.hpp"
#include "speech/near_words.hpp"
#include "speech/speech_evaluation.hpp"
#include "speech/vocabulary.hpp"

namespace {

using cubsim::speech::CorpusVoice;

bool listed(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

struct Renditions {
  int count = 1;
  std::vector<std::string> held_out_accents, held_out_variants;  // these voices get one

  int of(const std::string& accent, const std::string& variant) const {
    return listed(held_out_accents, accent) || listed(held_out_variants, variant) ? 1 : count;
  }
};

// The speeds (words per minute) and pitches voices take in turn.
constexpr int kSpeeds[] = {140, 160, 180, 150, 170};
constexpr int kPitches[] = {40, 55, 70, 50, 35, 60, 45};

std::vector<CorpusVoice> voices(const std::vector<std::string>& accents,
                                const std::vector<std::string>& variants,
                                const Renditions& renditions) {
  std::vector<CorpusVoice> out;
  size_t n = 0;
  for (const auto& accent : accents)
    for (const auto& variant : variants) {
      // Steps of 2 speeds and 3 pitches keep up to 5 renditions of a voice all different.
      for (size_t r = 0; r < static_cast<size_t>(renditions.of(accent, variant)); ++r)
        out.push_back({accent, variant, kSpeeds[(n + 2 * r) % 5], kPitches[(n + 3 * r) % 7]});
      ++n;
    }
  return out;
}

// Every mixed accent of two different accents of `accents`, each said by `per_mix` of the
// variants in turn, their speeds and pitches varying as voices() does.
std::vector<CorpusVoice> mixed_voices(const std::vector<std::string>& accents,
                                      const std::vector<std::string>& variants, int per_mix) {
  std::vector<CorpusVoice> out;
  size_t n = 0;
  for (const auto& sounds : accents)
    for (const auto& habits : accents) {
      if (sounds == habits) continue;
      for (int k = 0; k < per_mix; ++k, ++n)
        out.push_back({sounds + cubsim::speech::kAccentMix + habits, variants[n % variants.size()],
                       kSpeeds[n % 5], kPitches[n % 7]});
    }
  return out;
}

// The vocabulary's near words (near_words.hpp): those of the corpus's index when it has one, so
// that an extended corpus says the same ones, else made from how a reference voice says each
// word, and the index written.
std::vector<cubsim::speech::NearWord> near_words_of(const cubsim::speech::Vocabulary& vocabulary,
                                                    cubsim::speech::EspeakSynthesiser& synthesiser,
                                                    const std::filesystem::path& out, int count) {
  const auto index = out / "near_words.txt";
  if (std::filesystem::exists(index)) return cubsim::speech::read_near_words(index);
  const CorpusVoice reference{"en-gb", "m1", 160, 50};
  std::vector<cubsim::speech::PhonemeAlignment> said;
  std::vector<std::vector<std::string>> sounds;
  for (const std::string& label : vocabulary.labels) {
    if (label.find(' ') != std::string::npos)
      throw std::invalid_argument("--near-words: '" + label +
                                  "' is not one word; near words are of single words (the words "
                                  "vocabulary)");
    said.push_back(synthesiser.say_aligned(label, reference).phonemes);
    sounds.push_back(cubsim::speech::sounds_of(said.back()));
  }
  std::vector<cubsim::speech::NearWord> all;
  for (size_t i = 0; i < vocabulary.labels.size(); ++i)
    for (auto& near : cubsim::speech::near_words(vocabulary.labels[i], said[i], sounds, count))
      all.push_back(std::move(near));
  cubsim::speech::write_near_words(index, all);
  return all;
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
  Renditions renditions;
  bool fillers = false;
  std::vector<std::string> mix_accents;
  int variants_per_mix = 2;
  app.add_option("--out", out, "folder for the WAV files")->required();
  app.add_option("--vocabulary", vocabulary_name, "words, phrases or commands");
  app.add_option("--accents", accents, "espeak-ng voices")->delimiter(',');
  app.add_option("--variants", variants,
                 "espeak-ng variants by file name: m1..m8, f1..f5, adam, klatt, steph, ...")
      ->delimiter(',');
  app.add_option("--sample-rate", sample_rate, "Hz");
  app.add_option("--renditions", renditions.count,
                 "speeds and pitches of each voice not held out, 1..5");
  app.add_option("--held-out-accents", renditions.held_out_accents,
                 "accents said in one rendition only")
      ->delimiter(',');
  app.add_option("--held-out-variants", renditions.held_out_variants,
                 "variants said in one rendition only")
      ->delimiter(',');
  app.add_option("--fillers", fillers,
                 "1: also the vocabulary's fillers, in the voices that are not held out");
  app.add_option("--mix-accents", mix_accents,
                 "instead: every mixed accent P~R of two of these training accents")
      ->delimiter(',');
  app.add_option("--variants-per-mix", variants_per_mix, "variants saying each mixed accent");
  int near_word_count = 0;
  app.add_option("--near-words", near_word_count,
                 "K: also K near words of each vocabulary word (one sound changed, dropped or "
                 "added) as fillers, in the voices that are not held out");
  CLI11_PARSE(app, argc, argv);
  try {
    if (renditions.count < 1 || renditions.count > 5)
      throw std::invalid_argument("--renditions " + std::to_string(renditions.count) +
                                  ": use 1 to 5 speeds and pitches per voice");
    const cubsim::speech::Vocabulary vocabulary = cubsim::speech::vocabulary(vocabulary_name);
    std::filesystem::create_directories(out);
    cubsim::speech::EspeakSynthesiser synthesiser;
    std::vector<std::string> labels = vocabulary.labels;
    labels.insert(labels.end(), vocabulary.out_of_vocabulary.begin(),
                  vocabulary.out_of_vocabulary.end());
    if (near_word_count < 0)
      throw std::invalid_argument("--near-words " + std::to_string(near_word_count) +
                                  ": give 0 (none) or more near words per word");
    fillers = fillers || near_word_count > 0;  // near words are fillers
    if (fillers) {
      // Fillers are training material: never said by a held-out voice.
      const cubsim::speech::VoiceSplit split;
      if (renditions.held_out_accents.empty() && renditions.held_out_variants.empty())
        renditions.held_out_accents = split.test_accents,
        renditions.held_out_variants = split.test_variants;
      labels.insert(labels.end(), vocabulary.fillers.begin(), vocabulary.fillers.end());
    }
    // What each label is said as: itself, or a near word's phonemes.
    std::map<std::string, std::string> spoken_as;
    if (near_word_count > 0) {
      for (const auto& near : near_words_of(vocabulary, synthesiser, out, near_word_count))
        spoken_as[near.label] = "[[" + near.phonemes + "]]", labels.push_back(near.label);
    }
    if (!mix_accents.empty() &&
        (mix_accents.size() < 2 || variants_per_mix < 1 || variants.empty()))
      throw std::invalid_argument(
          "--mix-accents needs two accents or more, and --variants-per-mix 1 or more");
    const bool mixing = !mix_accents.empty();
    const cubsim::speech::VoiceSplit held_out;
    for (const auto& accent : mix_accents)
      if (listed(held_out.test_accents, accent))
        throw std::invalid_argument("--mix-accents " + accent +
                                    ": a held-out accent; mix training accents only");
    for (const auto& variant : variants)
      if (mixing && listed(held_out.test_variants, variant))
        throw std::invalid_argument("--variants " + variant +
                                    ": a held-out variant cannot say mixed accents");
    const auto first_rendition = mixing ? mixed_voices(mix_accents, variants, variants_per_mix)
                                        : voices(accents, variants, Renditions{});
    const auto all_voices = mixing ? first_rendition : voices(accents, variants, renditions);
    long written = 0;
    for (const CorpusVoice& voice : all_voices)
      for (const std::string& label : labels) {
        if (mixing && listed(vocabulary.out_of_vocabulary, label)) continue;
        // Words to reject are heard only from held-out voices, so extra renditions leave
        // them out.
        const bool extra = std::find(first_rendition.begin(), first_rendition.end(), voice) ==
                           first_rendition.end();
        if (extra && !listed(vocabulary.labels, label)) continue;
        const bool held_out = listed(renditions.held_out_accents, voice.accent) ||
                              listed(renditions.held_out_variants, voice.variant);
        if (held_out && (listed(vocabulary.fillers, label) || cubsim::speech::is_near_word(label)))
          continue;
        const auto file = out / cubsim::speech::corpus_file_name(label, voice);
        const auto alignment_file = cubsim::speech::alignment_path(file);
        if (std::filesystem::exists(file) && std::filesystem::exists(alignment_file)) continue;
        const auto text = spoken_as.find(label);
        auto said = synthesiser.say_aligned(text == spoken_as.end() ? label : text->second, voice);
        auto clip = cubsim::audio::resample(said.clip, sample_rate);
        // espeak-ng trims its output; a recording has quiet before and after the word.
        const std::vector<float> quiet(static_cast<size_t>(sample_rate * 0.3), 0.0f);
        clip.samples.insert(clip.samples.begin(), quiet.begin(), quiet.end());
        clip.samples.insert(clip.samples.end(), quiet.begin(), quiet.end());
        cubsim::audio::write_clip(file, clip);
        cubsim::speech::write_alignment(
            alignment_file,
            cubsim::speech::shifted(std::move(said.phonemes),
                                    static_cast<double>(quiet.size()) / sample_rate));
        ++written;
      }
    std::printf("%ld new utterances of %zu labels (%zu in the vocabulary) in %s\n", written,
                labels.size(), vocabulary.labels.size(), out.c_str());
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "speech_corpus: %s\n", e.what());
    return 1;
  }
}
