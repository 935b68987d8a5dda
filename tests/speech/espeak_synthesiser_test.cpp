// Named espeak-ng variants (the training voices of the seventh round) are said in their own
// voice, and a variant espeak-ng does not ship is refused instead of said in the plain voice;
// espeak-ng says when it said which phoneme.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <speech/espeak_synthesiser.hpp>
#include <speech/near_words.hpp>
#include <stdexcept>
#include <string>
#include <vector>

namespace {

using cubsim::speech::CorpusVoice;

// espeak-ng does not start again in a process once it was terminated: one for both tests.
cubsim::speech::EspeakSynthesiser& shared_synthesiser() {
  static cubsim::speech::EspeakSynthesiser synthesiser;
  return synthesiser;
}

std::vector<float> said(const std::string& variant) {
  return shared_synthesiser().say("reach red ball", CorpusVoice{"en-gb", variant, 160, 50}).samples;
}

TEST(EspeakSynthesiser, NamedVariantsEachSoundTheirOwn) {
  // espeak-ng says a variant it cannot find in the plain voice, so clips that all differ show
  // that each variant was found.
  const std::vector<std::string> variants = {"m3", "adam", "Alex", "klatt", "steph", "belinda"};
  std::vector<std::vector<float>> clips;
  for (const auto& variant : variants) clips.push_back(said(variant));
  for (size_t i = 0; i < clips.size(); ++i)
    for (size_t j = i + 1; j < clips.size(); ++j)
      EXPECT_NE(clips[i], clips[j]) << variants[i] << " and " << variants[j] << " sound the same";
}

TEST(EspeakSynthesiser, AMixedAccentSoundsLikeNeitherOfItsAccents) {
  // Scottish sounds with RP habits, RP sounds with Scottish habits, each plain accent, and
  // American sounds with RP habits: a mix sounds of its first accent's phoneme table.
  const std::vector<std::string> accents = {"en-gb-scotland~en-gb-x-rp",
                                            "en-gb-x-rp~en-gb-scotland", "en-gb-scotland",
                                            "en-gb-x-rp", "en-us~en-gb-x-rp"};
  std::vector<std::vector<float>> clips;
  for (const auto& accent : accents)
    clips.push_back(shared_synthesiser().say("bottle", CorpusVoice{accent, "m1", 160, 50}).samples);
  for (size_t i = 0; i < clips.size(); ++i) {
    EXPECT_GT(clips[i].size(), 1000u) << accents[i];
    for (size_t j = i + 1; j < clips.size(); ++j)
      EXPECT_NE(clips[i], clips[j]) << accents[i] << " and " << accents[j] << " sound the same";
  }
  // The variant is heard in a mixed accent too.
  EXPECT_NE(clips[0],
            shared_synthesiser().say("bottle", CorpusVoice{accents[0], "f2", 160, 50}).samples);
}

TEST(EspeakSynthesiser, SaysWhichPhonemeItSaidWhen) {
  const auto said = shared_synthesiser().say_aligned("green", CorpusVoice{"en-gb", "m1", 160, 50});
  std::vector<std::string> names;
  for (const auto& span : said.phonemes)
    if (span.name[0] != '_') names.push_back(span.name);  // not the pauses
  EXPECT_EQ(names, (std::vector<std::string>{"g", "r", "i:", "n"}));
  const double seconds = static_cast<double>(said.clip.samples.size()) / said.clip.sample_rate;
  ASSERT_FALSE(said.phonemes.empty());
  EXPECT_NEAR(said.phonemes.back().end, seconds, 1e-9);
  for (size_t i = 0; i < said.phonemes.size(); ++i) {
    EXPECT_LE(said.phonemes[i].begin, said.phonemes[i].end);
    if (i > 0) {
      EXPECT_DOUBLE_EQ(said.phonemes[i].begin, said.phonemes[i - 1].end);
    }
  }
  // The vowel is louder than the stop before it: the times are those of the samples.
  const auto rms = [&](const cubsim::speech::PhonemeSpan& span) {
    double sum = 0;
    const auto from = static_cast<size_t>(span.begin * said.clip.sample_rate);
    const auto to = static_cast<size_t>(span.end * said.clip.sample_rate);
    for (size_t i = from; i < to; ++i) sum += said.clip.samples[i] * said.clip.samples[i];
    return std::sqrt(sum / static_cast<double>(std::max<size_t>(to - from, 1)));
  };
  const auto named = [&](const std::string& name) {
    for (const auto& span : said.phonemes)
      if (span.name == name) return span;
    return cubsim::speech::PhonemeSpan{};
  };
  EXPECT_GT(rms(named("i:")), 2 * rms(named("g")));
  EXPECT_GT(rms(named("i:")), 1.5 * rms(named("n")));
}

TEST(EspeakSynthesiser, SaysPhonemesWithinDoubleBrackets) {
  // "treen", a near word of green (near_words.hpp), said from its phonemes.
  const auto said =
      shared_synthesiser().say_aligned("[[tr'i:n]]", CorpusVoice{"en-gb", "m1", 160, 50});
  EXPECT_EQ(cubsim::speech::sounds_of(said.phonemes),
            (std::vector<std::string>{"t", "r", "i:", "n"}));
}

TEST(EspeakSynthesiser, RefusesAVariantEspeakDoesNotShipNamingIt) {
  try {
    said("nosuchvariant");
    FAIL() << "an unknown variant was said";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nosuchvariant"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("--voices=variant"), std::string::npos) << e.what();
  }
}

}  // namespace
