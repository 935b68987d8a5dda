#include "speech/speech_evaluation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cubsim/nn/model_file.hpp>
#include <cubsim/nn/random.hpp>
#include <functional>
#include <limits>
#include <microphone/wav_file.hpp>
#include <optional>
#include <set>
#include <stdexcept>

#include "speech/fraction_interval.hpp"
#include "speech/near_words.hpp"
#include "speech/phoneme_alignment.hpp"

namespace cubsim::speech {
namespace {

bool contains(const std::vector<std::string>& list, const std::string& item) {
  return std::find(list.begin(), list.end(), item) != list.end();
}

struct Utterance {
  CorpusEntry entry;
  std::vector<float> samples;
  PhonemeAlignment phonemes;  // read for training material when the projection's classes are
};

bool phoneme_classes(const EvaluationSettings& settings) {
  return settings.template_projection_classes == "phonemes";
}

// A corpus file heard; with phoneme classes, a training file's alignment is read too, so that
// a missing or broken one is named before anything is trained.
Utterance read_utterance(const CorpusEntry& entry, const EvaluationSettings& settings,
                         bool training_material) {
  Utterance u{entry, audio::read_clip_at(entry.path, settings.features.sample_rate).samples, {}};
  if (training_material && phoneme_classes(settings))
    u.phonemes = read_alignment(alignment_path(entry.path));
  return u;
}

struct CorpusSplit {
  std::vector<Utterance> training, test_known, test_unknown;
  // With validation voices: `training` is `fit` and `validation_known` together.
  std::vector<Utterance> fit, validation_known, validation_unknown;
  // The vocabulary's fillers said by training voices, and by the fitting voices among them.
  std::vector<Utterance> fillers, fit_fillers;
  std::set<std::string> training_voices, test_voices;
};

// Mixed accents are training material: one made of a held-out accent or variant would teach
// the templates what testing is to find new.
void refuse_held_out_mix(const CorpusEntry& entry, const VoiceSplit& split) {
  const CorpusVoice voice = parse_voice(entry.voice);
  for (const std::string& accent : accent_components(voice.accent))
    if (contains(split.test_accents, accent) || contains(split.test_variants, voice.variant))
      throw std::runtime_error(entry.path.string() + ": the mixed voice " + entry.voice +
                               " is made of the held-out accent or variant " +
                               (contains(split.test_accents, accent) ? accent : voice.variant) +
                               "; mix training accents and variants only");
}

// Whether a mixed voice is made of any of these accents or is of one of these variants.
bool mixes_in(const CorpusVoice& voice, const std::vector<std::string>& accents,
              const std::vector<std::string>& variants) {
  if (contains(variants, voice.variant)) return true;
  for (const std::string& accent : accent_components(voice.accent))
    if (contains(accents, accent)) return true;
  return false;
}

CorpusSplit split_corpus(const std::filesystem::path& corpus, const Vocabulary& vocabulary,
                         const EvaluationSettings& settings) {
  CorpusSplit split;
  for (const CorpusEntry& entry : list_corpus(corpus)) {
    const bool known = contains(vocabulary.labels, entry.label);
    const bool held_out = settings.split.held_out(entry.voice);
    const CorpusVoice voice = parse_voice(entry.voice);
    const bool mixed = is_mixed_accent(voice.accent);
    if (mixed) refuse_held_out_mix(entry, settings.split);
    const bool validation = !held_out && !mixed &&
                            (contains(settings.validation.accents, voice.accent) ||
                             contains(settings.validation.variants, voice.variant));
    // A mixed voice made of a validation accent or variant would let the fitting templates
    // hear what validation is to find new; it joins the final templates alone.
    const bool fits =
        !mixed || !mixes_in(voice, settings.validation.accents, settings.validation.variants);
    // Fillers are training material; a held-out voice's are never heard.
    if (contains(vocabulary.fillers, entry.label) || is_near_word(entry.label)) {
      if (held_out || !settings.use_fillers) continue;
      Utterance u = read_utterance(entry, settings, settings.template_projection_fillers);
      if (!validation && fits) split.fit_fillers.push_back(u);
      split.fillers.push_back(std::move(u));
      continue;
    }
    // Unknown words are only ever heard in validation and testing (with every accent left out
    // in turn, every training voice's are validation material).
    if (!known && !held_out && !validation && !settings.validation.leave_one_accent_out) continue;
    // No fold validates a mixed voice, so its unknown words would never be heard.
    if (!known && mixed) continue;
    Utterance u = read_utterance(entry, settings, known && !held_out);
    if (held_out) {
      split.test_voices.insert(entry.voice);
      (known ? split.test_known : split.test_unknown).push_back(std::move(u));
    } else if (!known) {
      split.validation_unknown.push_back(std::move(u));
    } else {
      split.training_voices.insert(entry.voice);
      if (validation)
        split.validation_known.push_back(u);
      else if (fits)
        split.fit.push_back(u);
      split.training.push_back(std::move(u));
    }
  }
  if (settings.validation.leave_one_accent_out) {
    std::set<std::string> accents;
    for (const Utterance& u : split.training)
      if (!is_mixed_accent(parse_voice(u.entry.voice).accent))
        accents.insert(parse_voice(u.entry.voice).accent);
    if (accents.size() < 2)
      throw std::runtime_error(corpus.string() +
                               ": leaving one accent out needs training voices of two accents "
                               "or more");
  } else if (settings.validation.enabled() && (split.fit.empty() || split.validation_known.empty()))
    throw std::runtime_error(corpus.string() +
                             ": the validation accents and variants leave no fitting or "
                             "no validation voice among the training voices; name others");
  if (split.training.empty() || split.test_known.empty())
    throw std::runtime_error(corpus.string() + ": needs utterances of the '" + vocabulary.name +
                             "' vocabulary in both training and held-out voices");
  return split;
}

std::vector<LabelledPatterns> training_patterns(const std::vector<Utterance>& utterances,
                                                FeatureExtractor& extractor,
                                                const std::string& prototype_groups) {
  std::vector<LabelledPatterns> out;
  for (const Utterance& u : utterances) {
    auto patterns = extractor.temporal_patterns(u.samples);
    if (!patterns)
      throw std::runtime_error(u.entry.path.string() + ": no speech found in the utterance");
    out.push_back(
        {u.entry.label, std::move(*patterns), prototype_group(u.entry.voice, prototype_groups)});
  }
  return out;
}

std::vector<float> with_white_noise(const std::vector<float>& samples, int sample_rate,
                                    double snr_db, nn::Rng& rng) {
  double power = 0;
  size_t count = 0;
  if (const auto span = find_speech(samples, sample_rate))
    for (size_t i = span->begin; i < span->end; ++i, ++count)
      power += double(samples[i]) * samples[i];
  const double noise_sd = std::sqrt(power / std::max<size_t>(count, 1) / std::pow(10, snr_db / 10));
  std::vector<float> noisy = samples;
  for (float& s : noisy) s += static_cast<float>(noise_sd * nn::normal(rng));
  return noisy;
}

struct Scores {
  long correct = 0, nearest_correct = 0, nearest_pb_correct = 0, rejected = 0, count = 0;
  long rejected_by_filler = 0;
  double recognition_seconds = 0, audio_seconds = 0;
  // Per utterance, to trade the template test's reach off afterwards.
  std::vector<double> template_distance;
  std::vector<bool> right_unless_templates, rejected_unless_templates;
  // Per utterance, to trade the template weight off afterwards: every word's score and the
  // index of the right word (labels' size when it is not in the vocabulary).
  std::vector<std::vector<WordScore>> word_scores;
  std::vector<size_t> right_word;
  std::vector<std::string> voice;
  // Per scored utterance: relative distance to the nearest filler (infinity without fillers).
  std::vector<double> filler_distance;
  // Per utterance, to report a list of voices apart.
  std::vector<std::string> utterance_voice;
  std::vector<bool> utterance_right, utterance_nearest_right;
};

// Accuracy and accuracy without rejection over the utterances of the listed voices (a voice
// "ACCENT+VARIANT" stands for all its speeds and pitches).
std::pair<double, double> listed_voices_accuracy(const Scores& s,
                                                 const std::vector<std::string>& voices) {
  long count = 0, right = 0, nearest = 0;
  for (size_t u = 0; u < s.utterance_voice.size(); ++u) {
    const std::string& voice = s.utterance_voice[u];
    if (std::none_of(voices.begin(), voices.end(), [&](const std::string& v) {
          return voice == v || voice.rfind(v + "-", 0) == 0;
        }))
      continue;
    ++count, right += s.utterance_right[u], nearest += s.utterance_nearest_right[u];
  }
  return {count ? double(right) / double(count) : 0.0,
          count ? double(nearest) / double(count) : 0.0};
}

size_t word_index(const SpeechModel& model, const std::string& label) {
  const auto& labels = model.labels();
  return static_cast<size_t>(std::find(labels.begin(), labels.end(), label) - labels.begin());
}

Scores score(const SpeechModel& model, FeatureExtractor& extractor,
             const std::vector<Utterance>& utterances, int sample_rate, double snr_db,
             nn::Rng* noise) {
  Scores s;
  for (const Utterance& u : utterances) {
    const std::vector<float> samples =
        noise ? with_white_noise(u.samples, sample_rate, snr_db, *noise) : u.samples;
    const auto start = std::chrono::steady_clock::now();
    const auto patterns = extractor.temporal_patterns(samples);
    const Recognition r = model.recognise(patterns);
    s.recognition_seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (patterns) {
      s.word_scores.push_back(model.ensemble_word_scores(*patterns));
      s.right_word.push_back(word_index(model, u.entry.label));
      s.voice.push_back(u.entry.voice);
      s.filler_distance.push_back(
          model.templates().filler_distance(model.template_input(*patterns)));
    }
    s.audio_seconds += static_cast<double>(samples.size()) / sample_rate;
    ++s.count;
    s.rejected += r.rejected;
    s.rejected_by_filler += r.rejected_by_filler;
    s.nearest_correct += r.label == u.entry.label;
    s.nearest_pb_correct += r.nearest_pb_label == u.entry.label;
    s.correct += !r.rejected && r.label == u.entry.label;
    s.utterance_voice.push_back(u.entry.voice);
    s.utterance_right.push_back(!r.rejected && r.label == u.entry.label);
    s.utterance_nearest_right.push_back(r.label == u.entry.label);
    s.template_distance.push_back(r.template_distance);
    s.rejected_unless_templates.push_back(r.rejected_by_error);
    s.right_unless_templates.push_back(!r.rejected_by_error && r.label == u.entry.label);
  }
  return s;
}

// Accuracy on known words and rejection of unknown ones had the templates' reach been
// `factor` times what it is (only the template test's share of the rejections changes).
std::pair<double, double> template_trade_off(const Scores& known, const Scores& unknown,
                                             double factor) {
  long right = 0, rejected = 0;
  for (size_t i = 0; i < known.template_distance.size(); ++i)
    right += known.right_unless_templates[i] && known.template_distance[i] <= factor;
  for (size_t i = 0; i < unknown.template_distance.size(); ++i)
    rejected += unknown.rejected_unless_templates[i] || unknown.template_distance[i] > factor;
  return {known.count ? double(right) / double(known.count) : 0.0,
          unknown.count ? double(rejected) / double(unknown.count) : 0.0};
}

// The chosen word's combined score of each utterance.
std::vector<std::pair<bool, double>> chosen_scores(const Scores& s, double weight) {
  std::vector<std::pair<bool, double>> out;
  for (size_t u = 0; u < s.word_scores.size(); ++u) {
    const auto& scores = s.word_scores[u];
    const auto chosen = std::min_element(scores.begin(), scores.end(), [&](auto& a, auto& b) {
      return a.combined(weight) < b.combined(weight);
    });
    out.push_back({static_cast<size_t>(chosen - scores.begin()) == s.right_word[u],
                   chosen->combined(weight)});
  }
  return out;
}

// Accuracy without rejection had the word been chosen with this template weight.
double accuracy_at_template_weight(const Scores& s, double weight, long count) {
  long right = 0;
  for (const auto& [correct, score] : chosen_scores(s, weight)) right += correct;
  return count ? double(right) / double(count) : 0.0;
}

// Accuracy on known words and rejection of unknown ones had the combined rejection threshold
// been this quantile of the training utterances' combined scores.
std::pair<double, double> combined_rejection_trade_off(const Scores& training, const Scores& known,
                                                       const Scores& unknown, double weight,
                                                       double quantile) {
  std::vector<double> reference;
  for (const auto& [right, score] : chosen_scores(training, weight)) reference.push_back(score);
  if (reference.empty()) return {0.0, 0.0};
  std::sort(reference.begin(), reference.end());
  const double threshold = reference[static_cast<size_t>(quantile * double(reference.size() - 1))];
  long right = 0, rejected = 0;
  for (const auto& [correct, score] : chosen_scores(known, weight))
    right += correct && score <= threshold;
  for (const auto& [correct, score] : chosen_scores(unknown, weight)) rejected += score > threshold;
  return {known.count ? double(right) / double(known.count) : 0.0,
          unknown.count ? double(rejected) / double(unknown.count) : 0.0};
}

void write_scores_csv(const std::filesystem::path& path,
                      const std::vector<std::pair<const char*, const Scores*>>& sets) {
  std::FILE* file = std::fopen(path.c_str(), "w");
  if (!file) throw std::runtime_error(path.string() + ": cannot write the scores CSV");
  for (const auto& [name, s] : sets)
    for (size_t u = 0; u < s->word_scores.size(); ++u) {
      std::fprintf(file, "%s,%s,%zu", name, s->voice[u].c_str(), s->right_word[u]);
      for (const WordScore& w : s->word_scores[u])
        std::fprintf(file, ",%.6g,%.6g", w.error, w.template_distance);
      std::fprintf(file, ",%.6g\n", s->filler_distance[u]);
    }
  std::fclose(file);
}

double fraction(long part, long whole) {
  return whole ? double(part) / double(whole) : 0.0;
}

long noise_rejections(const SpeechModel& model, FeatureExtractor& extractor, int clips,
                      int sample_rate, nn::Rng& rng) {
  long rejected = 0;
  for (int c = 0; c < clips; ++c) {
    std::vector<float> noise(static_cast<size_t>(sample_rate));
    const double level = 0.02 + 0.2 * nn::uniform01(rng);
    for (float& s : noise) s = static_cast<float>(level * nn::normal(rng));
    rejected += model.recognise(extractor.temporal_patterns(noise)).rejected;
  }
  return rejected;
}

struct TrajectoryBounds {
  double nearest_trajectory = 0, nearest_word_mean = 0, nearest_accent_mean = 0, nearest_three = 0;
  // With several warps: the nearest training trajectory over every warp of the heard utterance.
  double nearest_trajectory_any_warp = 0;
  // The same nearest-neighbour test on the band patterns themselves, before the SOM.
  double nearest_patterns = 0, nearest_patterns_any_warp = 0;
};

// How much of the word the SOM trajectories carry at all, whatever the RNNPB makes of them,
// under trajectory_distance with this band: the share of held-out utterances whose nearest
// training trajectory is of the same word, whose nearest word-mean trajectory is (what one
// prototype per word, as one PB per word, can reach without a learned metric), whose nearest
// accent mean of a word is, and whose word with the smallest mean distance to its three
// nearest training trajectories is.
TrajectoryBounds trajectory_bounds(const SpeechModel& model, FeatureExtractor& extractor,
                                   const std::vector<Utterance>& training,
                                   const std::vector<Utterance>& test, int band) {
  const auto trajectories = [&](const std::vector<Utterance>& utterances) {
    std::vector<nn::Sequence> out;
    for (const Utterance& u : utterances) {
      const auto patterns = extractor.temporal_patterns(u.samples);
      out.push_back(patterns ? model.som_trajectory(*patterns) : nn::Sequence());
    }
    return out;
  };
  const std::vector<nn::Sequence> known = trajectories(training), heard = trajectories(test);
  const auto& labels = model.labels();
  std::map<std::pair<size_t, std::string>, std::pair<nn::Sequence, int>> sums;
  std::vector<size_t> word_of(known.size());
  for (size_t k = 0; k < known.size(); ++k) {
    word_of[k] = word_index(model, training[k].entry.label);
    for (const std::string& group : {std::string(), parse_voice(training[k].entry.voice).accent}) {
      auto& [sum, count] = sums[{word_of[k], group}];
      sum = count ? Eigen::MatrixXd(sum + known[k]) : known[k];
      ++count;
    }
  }
  // The band patterns, or with template cepstra those cepstra.
  const int bands = model.features().bands;
  const bool cepstra = model.features().template_cepstra > 0;
  const auto compared = [&](const Eigen::MatrixXd& patterns) -> Eigen::MatrixXd {
    return cepstra ? Eigen::MatrixXd(cepstra_part(patterns, bands))
                   : Eigen::MatrixXd(som_part(patterns, bands));
  };
  std::vector<Eigen::MatrixXd> known_patterns;
  for (const Utterance& u : training) {
    const auto patterns = extractor.temporal_patterns(u.samples);
    known_patterns.push_back(patterns ? compared(*patterns) : Eigen::MatrixXd());
  }
  // The word of the training utterance whose patterns lie nearest any of these.
  const auto nearest_patterns_word = [&](const std::vector<Eigen::MatrixXd>& heard_patterns) {
    std::pair<double, size_t> best{std::numeric_limits<double>::infinity(), model.labels().size()};
    for (const Eigen::MatrixXd& heard_all : heard_patterns) {
      const Eigen::MatrixXd patterns = compared(heard_all);
      for (size_t k = 0; k < known_patterns.size(); ++k)
        if (known_patterns[k].size())
          best =
              std::min(best, {trajectory_distance(patterns, known_patterns[k], band), word_of[k]});
    }
    return best.second;
  };
  long patterns_correct = 0, patterns_any_warp_correct = 0;
  const auto nearest_word = [&](const std::vector<std::pair<double, size_t>>& candidates) {
    const auto best = std::min_element(candidates.begin(), candidates.end());
    return best == candidates.end() ? labels.size() : best->second;
  };
  long correct = 0, mean_correct = 0, accent_correct = 0, three_correct = 0, any_warp_correct = 0;
  const bool warping = extractor.config().warps.size() > 1;
  for (size_t t = 0; t < heard.size(); ++t) {
    const size_t right = word_index(model, test[t].entry.label);
    if (warping) {
      std::pair<double, size_t> best{std::numeric_limits<double>::infinity(), labels.size()};
      for (const Eigen::MatrixXd& patterns : extractor.patterns_per_warp(test[t].samples)) {
        const nn::Sequence trajectory = model.som_trajectory(patterns);
        for (size_t k = 0; k < known.size(); ++k)
          best = std::min(best, {trajectory_distance(trajectory, known[k], band), word_of[k]});
      }
      any_warp_correct += best.second == right;
    }
    patterns_correct +=
        nearest_patterns_word(extractor.patterns_per_warp(test[t].samples, false)) == right;
    if (warping)
      patterns_any_warp_correct +=
          nearest_patterns_word(extractor.patterns_per_warp(test[t].samples)) == right;
    std::vector<std::vector<double>> per_word(labels.size());
    std::vector<std::pair<double, size_t>> nearest, means, accents, three;
    for (size_t k = 0; k < known.size(); ++k) {
      const double d = trajectory_distance(heard[t], known[k], band);
      nearest.push_back({d, word_of[k]});
      per_word[word_of[k]].push_back(d);
    }
    for (size_t w = 0; w < labels.size(); ++w) {
      auto& d = per_word[w];
      const size_t k = std::min<size_t>(3, d.size());
      std::partial_sort(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(k), d.end());
      double sum = 0;
      for (size_t i = 0; i < k; ++i) sum += d[i];
      if (k) three.push_back({sum / double(k), w});
    }
    for (const auto& [key, mean] : sums)
      (key.second.empty() ? means : accents)
          .push_back({trajectory_distance(heard[t], mean.first / mean.second, band), key.first});
    correct += nearest_word(nearest) == right;
    mean_correct += nearest_word(means) == right;
    accent_correct += nearest_word(accents) == right;
    three_correct += nearest_word(three) == right;
  }
  const auto share = [&](long n) { return fraction(n, static_cast<long>(heard.size())); };
  return {share(correct),
          share(mean_correct),
          share(accent_correct),
          share(three_correct),
          share(any_warp_correct),
          share(patterns_correct),
          share(patterns_any_warp_correct)};
}

// The template test for a model trained without it (or with one mean per word), from the
// training voices' trajectories, one mean per word and voice group.
TrajectoryTemplates fit_templates(const SpeechModel& model, FeatureExtractor& extractor,
                                  const std::vector<Utterance>& training,
                                  const std::vector<std::string>& labels,
                                  const EvaluationSettings& settings) {
  std::vector<std::map<std::string, std::vector<nn::Sequence>>> by_word(labels.size());
  for (const Utterance& u : training) {
    const auto word = std::find(labels.begin(), labels.end(), u.entry.label) - labels.begin();
    if (const auto patterns = extractor.temporal_patterns(u.samples))
      by_word[static_cast<size_t>(word)][prototype_group(u.entry.voice, settings.template_groups)]
          .push_back(model.template_input(*patterns, settings.template_metric.features));
  }
  std::vector<std::vector<std::vector<nn::Sequence>>> groups(labels.size());
  for (size_t w = 0; w < labels.size(); ++w)
    for (auto& [group, trajectories] : by_word[w]) groups[w].push_back(std::move(trajectories));
  return TrajectoryTemplates::fit_groups(groups, settings.training.template_quantile,
                                         settings.training.template_margin,
                                         settings.template_metric);
}

// The phonemes the projection's classes are made of (none without phoneme classes).
std::set<std::string> phoneme_names(const CorpusSplit& split, const EvaluationSettings& settings) {
  std::set<std::string> names;
  const auto add = [&](const std::vector<Utterance>& utterances) {
    for (const Utterance& u : utterances)
      for (const PhonemeSpan& span : u.phonemes) names.insert(span.name);
  };
  add(split.training);
  if (settings.template_projection_fillers) add(split.fillers);
  return names;
}

// Refuses a projection that the templates' features cannot have, before anything is trained.
void check_template_projection(const EvaluationSettings& settings, const FeatureConfig& front_end) {
  const int n = settings.template_projection;
  const TemplateFeatures compared = settings.template_metric.features;
  const int columns =
      compared == TemplateFeatures::Cepstra ? front_end.template_columns() : front_end.bands;
  if (n < -1 || (n > 0 && (compared == TemplateFeatures::SomTrajectory || n > columns)))
    throw std::invalid_argument(
        "template_projection (--template-projection) " + std::to_string(n) + ": give 1 to the " +
        std::to_string(columns) +
        " features of templates of band patterns or cepstra (template_features, "
        "--template-features), 0 for none or -1 for the model's own");
  if (settings.template_projection_classes != "word-steps" &&
      (!phoneme_classes(settings) || n <= 0))
    throw std::invalid_argument(
        "template_projection_classes (--template-projection-classes) '" +
        settings.template_projection_classes +
        "': give word-steps or phonemes, with a template projection (--template-projection N)");
  if (settings.template_projection_fillers && (n <= 0 || !settings.use_fillers))
    throw std::invalid_argument(
        "template_projection_fillers (--template-projection-fillers) needs a template projection "
        "(--template-projection N) and the fillers (fillers, --fillers 1)");
  if (!(settings.template_projection_regularisation >= 0 &&
        settings.template_projection_regularisation <= 1))
    throw std::invalid_argument(
        "template_projection_regularisation (--template-projection-regularisation) must be in "
        "[0, 1], not " +
        std::to_string(settings.template_projection_regularisation));
}

// The template projection over phoneme classes: each step of each training utterance (and
// filler, with template_projection_fillers) a sample of the phoneme said at its centre; steps
// between phonemes are left out.
TemplateProjection fit_phoneme_projection(const SpeechModel& model, FeatureExtractor& extractor,
                                          const std::vector<Utterance>& training,
                                          const std::vector<Utterance>& fillers,
                                          const EvaluationSettings& settings) {
  std::vector<Eigen::RowVectorXd> rows;
  std::vector<int> labels;
  std::map<std::string, int> classes;
  const auto add = [&](const Utterance& u) {
    const auto patterns = extractor.temporal_patterns(u.samples);
    if (!patterns) return;
    const nn::Sequence input = model.template_input(*patterns, settings.template_metric.features);
    const std::vector<double> times = extractor.pattern_times(u.samples);
    for (Eigen::Index t = 0; t < input.rows(); ++t) {
      const std::string phoneme = phoneme_at(u.phonemes, times[static_cast<size_t>(t)]);
      if (phoneme.empty()) continue;
      labels.push_back(classes.emplace(phoneme, static_cast<int>(classes.size())).first->second);
      rows.emplace_back(input.row(t));
    }
  };
  for (const Utterance& u : training) add(u);
  if (settings.template_projection_fillers)
    for (const Utterance& u : fillers) add(u);
  if (rows.empty())
    throw std::runtime_error(
        "no step of a training utterance lies within a phoneme of its alignment; are the "
        ".phonemes files of these WAV files?");
  Eigen::MatrixXd stacked(static_cast<Eigen::Index>(rows.size()), rows[0].size());
  for (size_t i = 0; i < rows.size(); ++i) stacked.row(static_cast<Eigen::Index>(i)) = rows[i];
  return TemplateProjection::fit_labelled(stacked, labels, static_cast<int>(classes.size()),
                                          settings.template_projection,
                                          settings.template_projection_regularisation);
}

// The template projection of the model from the training utterances' template inputs, each
// utterance's steps samples of its word's classes (TemplateProjection::fit); with
// template_projection_fillers, every filler word's utterances are classes too.
TemplateProjection fit_projection(SpeechModel& model, FeatureExtractor& extractor,
                                  const std::vector<Utterance>& training,
                                  const std::vector<Utterance>& fillers,
                                  const std::vector<std::string>& labels,
                                  const EvaluationSettings& settings) {
  model.set_template_projection({});
  if (phoneme_classes(settings))
    return fit_phoneme_projection(model, extractor, training, fillers, settings);
  std::map<std::string, std::vector<nn::Sequence>> by_label;
  const auto add = [&](const Utterance& u) {
    if (const auto patterns = extractor.temporal_patterns(u.samples))
      by_label[u.entry.label].push_back(
          model.template_input(*patterns, settings.template_metric.features));
  };
  for (const Utterance& u : training) add(u);
  if (settings.template_projection_fillers)
    for (const Utterance& u : fillers) add(u);
  std::vector<std::vector<nn::Sequence>> classes;
  for (const std::string& label : labels) classes.push_back(std::move(by_label[label]));
  for (auto& [label, inputs] : by_label)
    if (!inputs.empty()) classes.push_back(std::move(inputs));
  return TemplateProjection::fit(classes, settings.template_projection,
                                 settings.template_projection_regularisation);
}

// The templates of the model and of every ensemble member, each member hearing the training
// utterances as it was trained (its own SOM's fit chooses their warps); the extractor is left
// hearing as the model does. The model's template projection is refitted first when asked
// (members keep none).
void fit_all_templates(SpeechModel& model, FeatureExtractor& extractor,
                       const std::vector<Utterance>& training,
                       const std::vector<Utterance>& fillers,
                       const std::vector<std::string>& labels, const EvaluationSettings& settings,
                       const std::function<void()>& hear_training) {
  for (SpeechModel& member : model.members()) {
    extractor.choose_warp_by(member.som_fit_criterion());
    member.templates() = fit_templates(member, extractor, training, labels, settings);
  }
  hear_training();
  if (settings.template_projection > 0)
    model.set_template_projection(
        fit_projection(model, extractor, training, fillers, labels, settings));
  else if (settings.template_projection == 0)
    model.set_template_projection({});
  model.templates() = fit_templates(model, extractor, training, labels, settings);
}

// The filler templates (TrajectoryTemplates::set_fillers) of the model alone, from these filler
// utterances heard as the training ones are; members keep none.
void fit_fillers(SpeechModel& model, FeatureExtractor& extractor,
                 const std::vector<Utterance>& fillers) {
  std::vector<nn::Sequence> heard;
  for (const Utterance& u : fillers)
    if (const auto patterns = extractor.temporal_patterns(u.samples))
      heard.push_back(model.template_input(*patterns));
  model.templates().set_fillers(heard);
}

// The bounds under `prefix` ("" for the held-out voices, "validation_" for the validation voices
// against the fitting ones), one key set per DTW band.
void report_bounds(std::map<std::string, double>& m, const std::string& prefix,
                   const TrajectoryBounds& bounds, int band) {
  const std::string suffix = band ? "_dtw_band" + std::to_string(band) : "";
  const std::string key = prefix + "accuracy_nearest_";
  m[key + "training_trajectory" + suffix] = bounds.nearest_trajectory;
  m[key + "word_mean_trajectory" + suffix] = bounds.nearest_word_mean;
  m[key + "accent_mean_trajectory" + suffix] = bounds.nearest_accent_mean;
  m[key + "three_trajectories" + suffix] = bounds.nearest_three;
  m[key + "training_trajectory_any_warp" + suffix] = bounds.nearest_trajectory_any_warp;
  m[key + "training_patterns" + suffix] = bounds.nearest_patterns;
  m[key + "training_patterns_any_warp" + suffix] = bounds.nearest_patterns_any_warp;
}

// The word an utterance's scores choose under a template weight, its score and confidence.
struct Choice {
  size_t word = 0;
  double score = 0, confidence = 0, template_distance = 0;
};

Choice choose(const std::vector<WordScore>& scores, double weight, int cohort) {
  Choice c;
  c.score = std::numeric_limits<double>::infinity();
  for (size_t w = 0; w < scores.size(); ++w)
    if (const double score = scores[w].combined(weight); score < c.score)
      c.score = score, c.word = w;
  c.confidence = confidence_of(scores, weight, c.word, cohort);
  c.template_distance = scores[c.word].template_distance;
  return c;
}

struct RuleChoice {
  double template_weight = 0, combined_rejection = 0, confidence_rejection = 0;
  double filler_rejection = 0;
  int confidence_cohort = 1;
  RejectionVerifier verifier;
  double accuracy = 0, rejected_unknown = 0, accuracy_without_rejection = 0;
  double worst_accent_rejected_unknown = 0;  // in the validation accent that rejects the fewest
};

// Every validation utterance's word scores (utterances without speech are rejected anyway).
struct ValidationScores {
  std::vector<std::pair<size_t, std::vector<WordScore>>> known;  // right word, scores
  std::vector<std::vector<WordScore>> unknown;
  std::vector<std::string> known_voice, unknown_voice;
  // Each scored utterance's distance to the nearest filler (infinity without fillers).
  std::vector<double> known_filler, unknown_filler;
  long known_count = 0, unknown_count = 0;
  // The accent of each scored unknown utterance (an index into unknown_accent_count) and the
  // number of unknown utterances of each accent, those without speech included.
  std::vector<size_t> unknown_accent;
  std::vector<long> unknown_accent_count;
  // Utterances the folds' templates were fitted on, fillers included, summed over the folds.
  long fold_fit_utterances = 0;
};

// The index of a rejection group (an accent, or a fold of held-out variants) in `groups`,
// added when new.
size_t group_index(std::vector<std::string>& groups, const std::string& group) {
  const auto found = std::find(groups.begin(), groups.end(), group);
  if (found != groups.end()) return static_cast<size_t>(found - groups.begin());
  groups.push_back(group);
  return groups.size() - 1;
}

// The index of the voice's accent in `accents`, added when new.
size_t accent_index(std::vector<std::string>& accents, const std::string& voice) {
  const std::string accent = parse_voice(voice).accent;
  const auto found = std::find(accents.begin(), accents.end(), accent);
  if (found != accents.end()) return static_cast<size_t>(found - accents.begin());
  accents.push_back(accent);
  return accents.size() - 1;
}

// Scores these validation utterances against the model's templates as they are, adding them
// to `v`; `accents` names the rejection groups of v.unknown_accent_count, kept over calls: each
// unknown utterance's accent, or `fold_group` for all of them when it is given.
void add_validation_scores(const SpeechModel& model, FeatureExtractor& extractor,
                           const std::vector<const Utterance*>& known,
                           const std::vector<const Utterance*>& unknown, ValidationScores& v,
                           std::vector<std::string>& accents, const std::string& fold_group = {}) {
  v.known_count += static_cast<long>(known.size());
  v.unknown_count += static_cast<long>(unknown.size());
  for (const Utterance* u : known)
    if (const auto patterns = extractor.temporal_patterns(u->samples)) {
      v.known.push_back({word_index(model, u->entry.label), model.ensemble_word_scores(*patterns)});
      v.known_voice.push_back(u->entry.voice);
      v.known_filler.push_back(model.templates().filler_distance(model.template_input(*patterns)));
    }
  for (const Utterance* u : unknown) {
    const size_t accent = fold_group.empty() ? accent_index(accents, u->entry.voice)
                                             : group_index(accents, fold_group);
    v.unknown_accent_count.resize(accents.size());
    ++v.unknown_accent_count[accent];
    if (const auto patterns = extractor.temporal_patterns(u->samples)) {
      v.unknown.push_back(model.ensemble_word_scores(*patterns));
      v.unknown_voice.push_back(u->entry.voice);
      v.unknown_filler.push_back(
          model.templates().filler_distance(model.template_input(*patterns)));
      v.unknown_accent.push_back(accent);
    }
  }
}

std::vector<const Utterance*> pointers(const std::vector<Utterance>& utterances) {
  std::vector<const Utterance*> out;
  for (const Utterance& u : utterances) out.push_back(&u);
  return out;
}

ValidationScores validation_scores(const SpeechModel& model, FeatureExtractor& extractor,
                                   const CorpusSplit& split) {
  ValidationScores v;
  std::vector<std::string> accents;
  add_validation_scores(model, extractor, pointers(split.validation_known),
                        pointers(split.validation_unknown), v, accents);
  return v;
}

// A validation fold: the utterances it scores, and those its templates must not hear either
// (mixed voices made of the fold's accent or of its variants).
struct FoldMembership {
  std::function<bool(const Utterance&)> validated, kept_out;
};

// Scores one validation fold: the training utterances `fold.validated` picks are scored against
// templates (and fillers) fitted on the others, its unknown utterances counted as `group`.
void add_fold_scores(SpeechModel& model, FeatureExtractor& extractor, const CorpusSplit& split,
                     const std::vector<std::string>& labels, const EvaluationSettings& settings,
                     const FoldMembership& fold, const std::string& group,
                     const std::function<void()>& hear_training,
                     const std::function<void()>& hear_new, ValidationScores& v,
                     std::vector<std::string>& groups) {
  std::vector<Utterance> fit, fillers;
  std::vector<const Utterance*> known, unknown;
  for (const Utterance& u : split.training)
    if (fold.validated(u))
      known.push_back(&u);
    else if (!fold.kept_out(u))
      fit.push_back(u);
  for (const Utterance& u : split.validation_unknown)
    if (fold.validated(u)) unknown.push_back(&u);
  for (const Utterance& u : split.fillers)
    if (!fold.validated(u) && !fold.kept_out(u)) fillers.push_back(u);
  v.fold_fit_utterances += static_cast<long>(fit.size() + fillers.size());
  fit_all_templates(model, extractor, fit, fillers, labels, settings, hear_training);
  if (settings.use_fillers) fit_fillers(model, extractor, fillers);
  hear_new();
  add_validation_scores(model, extractor, known, unknown, v, groups, group);
  hear_training();
}

// Leave one accent out (ValidationSettings::leave_one_accent_out): each training accent in turn
// is scored against templates (and fillers) fitted on the other accents' voices, so that every
// validation voice is of an accent the templates have not heard, as a held-out voice is. With
// validation variants, one fold more holds those variants out of every accent, as the held-out
// variants are: new voices of accents the templates have heard. The model's templates are left
// fitted on the last fold; the caller refits them.
ValidationScores leave_one_accent_out_scores(SpeechModel& model, FeatureExtractor& extractor,
                                             const CorpusSplit& split,
                                             const std::vector<std::string>& labels,
                                             const EvaluationSettings& settings,
                                             const std::function<void()>& hear_training,
                                             const std::function<void()>& hear_new) {
  const auto accent_of = [](const Utterance& u) { return parse_voice(u.entry.voice).accent; };
  const auto mixed = [&](const Utterance& u) { return is_mixed_accent(accent_of(u)); };
  std::vector<std::string> folds;
  for (const Utterance& u : split.training)
    if (!mixed(u)) accent_index(folds, u.entry.voice);
  ValidationScores v;
  std::vector<std::string> groups;
  for (const std::string& accent : folds) {
    const FoldMembership fold{[&](const Utterance& u) { return accent_of(u) == accent; },
                              [&](const Utterance& u) {
                                return mixed(u) &&
                                       contains(accent_components(accent_of(u)), accent);
                              }};
    add_fold_scores(model, extractor, split, labels, settings, fold, accent, hear_training,
                    hear_new, v, groups);
  }
  const auto& variants = settings.validation.variants;
  if (!variants.empty()) {
    std::string group = "variants";
    for (const std::string& variant : variants) group += " " + variant;
    const auto of_variants = [&](const Utterance& u) {
      return contains(variants, parse_voice(u.entry.voice).variant);
    };
    const FoldMembership fold{[&](const Utterance& u) { return !mixed(u) && of_variants(u); },
                              [&](const Utterance& u) { return mixed(u) && of_variants(u); }};
    add_fold_scores(model, extractor, split, labels, settings, fold, group, hear_training, hear_new,
                    v, groups);
  }
  return v;
}

// Appends the validation utterances' word scores (templates of the fitting voices) to the
// scores CSV, as write_scores_csv's rows "validation_known" and "validation_unknown" (the right
// word of an unknown one is the vocabulary's size), so rules can be chosen on them afterwards.
void append_validation_scores_csv(const std::filesystem::path& path, const ValidationScores& v,
                                  size_t words) {
  std::FILE* file = std::fopen(path.c_str(), "a");
  if (!file) throw std::runtime_error(path.string() + ": cannot write the scores CSV");
  const auto row = [&](const char* set, const std::string& voice, size_t right,
                       const std::vector<WordScore>& scores, double filler) {
    std::fprintf(file, "%s,%s,%zu", set, voice.c_str(), right);
    for (const WordScore& w : scores)
      std::fprintf(file, ",%.6g,%.6g", w.error, w.template_distance);
    std::fprintf(file, ",%.6g\n", filler);
  };
  for (size_t u = 0; u < v.known.size(); ++u)
    row("validation_known", v.known_voice[u], v.known[u].first, v.known[u].second,
        v.known_filler[u]);
  for (size_t u = 0; u < v.unknown.size(); ++u)
    row("validation_unknown", v.unknown_voice[u], words, v.unknown[u], v.unknown_filler[u]);
  std::fclose(file);
}

// The share of unknown utterances rejected in the accent that rejects the fewest; the scored
// ones are given by whether each was rejected, those without speech count as rejected.
double worst_accent_rejection(const ValidationScores& v, const std::vector<char>& rejected) {
  std::vector<long> accepted(v.unknown_accent_count.size(), 0);
  for (size_t u = 0; u < rejected.size(); ++u) accepted[v.unknown_accent[u]] += !rejected[u];
  double worst = 1;
  for (size_t a = 0; a < accepted.size(); ++a)
    worst = std::min(worst, 1 - fraction(accepted[a], v.unknown_accent_count[a]));
  return worst;
}

// The lowest threshold of the verifier's log-odds (accepting above it) at which the rejected
// share of the validation voices' unknown words (in every accent, when asked) reaches the target;
// the share rejected only grows with the threshold, so it is found by bisection over the
// unknown words' own log-odds. Infinity (reject everything) when even the highest falls short.
double verifier_threshold(const ValidationScores& v, const std::vector<double>& unknown_odds,
                          const ValidationSettings& settings) {
  std::vector<double> candidates = unknown_odds;
  std::sort(candidates.begin(), candidates.end());
  const auto targeted = [&](double threshold) {
    std::vector<char> rejected(unknown_odds.size());
    long count = v.unknown_count - static_cast<long>(unknown_odds.size());
    for (size_t u = 0; u < unknown_odds.size(); ++u)
      count += rejected[u] = unknown_odds[u] <= threshold;
    return settings.rejection_in_every_accent ? worst_accent_rejection(v, rejected)
                                              : fraction(count, v.unknown_count);
  };
  size_t low = 0, high = candidates.size();  // the answer's index lies in [low, high]
  while (low < high) {
    const size_t middle = (low + high) / 2;
    if (targeted(candidates[middle]) >= settings.unknown_rejection)
      high = middle;
    else
      low = middle + 1;
  }
  if (low == candidates.size()) return std::numeric_limits<double>::infinity();
  // No lower threshold reaches the target: everything below the first candidate accepts all.
  return low == 0 &&
                 targeted(-std::numeric_limits<double>::infinity()) >= settings.unknown_rejection
             ? -std::numeric_limits<double>::infinity()
             : candidates[low];
}

// The template weight, cohort and rejection verifier that recognise the most validation
// utterances of known words while rejecting the wanted share of unknown ones.
RuleChoice choose_verifier_on_validation(const ValidationScores& v,
                                         const ValidationSettings& settings) {
  RuleChoice best;
  best.accuracy = -1;
  for (const int cohort : settings.confidence_cohorts)
    for (const double weight : settings.template_weights) {
      std::vector<RecognitionEvidence> heard_right, unknown;
      std::vector<std::pair<bool, RecognitionEvidence>> known;
      long right_without_rejection = 0;
      for (size_t u = 0; u < v.known.size(); ++u) {
        const auto& [right, scores] = v.known[u];
        const size_t word = choose(scores, weight, cohort).word;
        const RecognitionEvidence e = evidence_of(scores, weight, word, cohort, v.known_filler[u]);
        right_without_rejection += word == right;
        known.push_back({word == right, e});
        if (word == right) heard_right.push_back(e);
      }
      for (size_t u = 0; u < v.unknown.size(); ++u)
        unknown.push_back(evidence_of(v.unknown[u], weight,
                                      choose(v.unknown[u], weight, cohort).word, cohort,
                                      v.unknown_filler[u]));
      RejectionVerifier verifier;
      try {
        verifier = RejectionVerifier::fit(heard_right, unknown, settings.verifier_ridge,
                                          settings.verifier_word_terms && !v.known.empty()
                                              ? static_cast<int>(v.known[0].second.size())
                                              : 0);
      } catch (const std::invalid_argument&) {
        continue;  // nothing heard right, or nothing to reject, under this weight
      }
      std::vector<double> unknown_odds;
      for (const RecognitionEvidence& e : unknown) unknown_odds.push_back(verifier.log_odds(e));
      verifier.set_threshold(verifier_threshold(v, unknown_odds, settings));
      long right = 0, rejected = v.unknown_count - static_cast<long>(unknown.size());
      std::vector<char> unknown_rejected(unknown.size());
      for (const auto& [correct, e] : known) right += correct && verifier.accepts(e);
      for (size_t u = 0; u < unknown.size(); ++u)
        rejected += unknown_rejected[u] = !verifier.accepts(unknown[u]);
      const double accuracy = fraction(right, v.known_count);
      if (accuracy <= best.accuracy) continue;
      best = {weight,
              0,
              0,
              0,
              cohort,
              verifier,
              accuracy,
              fraction(rejected, v.unknown_count),
              fraction(right_without_rejection, v.known_count),
              worst_accent_rejection(v, unknown_rejected)};
    }
  if (best.accuracy < 0)
    throw std::runtime_error(
        "no rejection verifier could be fitted on the validation voices: they need known words "
        "heard right and unknown words");
  return best;
}

// The template weight, combined threshold and confidence threshold that recognise the most
// validation utterances of known words while rejecting at least the wanted share of unknown
// ones (ValidationSettings::unknown_rejection; with rejection_in_every_accent, in each accent).
RuleChoice choose_rule_on_validation(const ValidationScores& v, const ValidationSettings& settings,
                                     bool with_fillers) {
  RuleChoice best;
  bool best_reaches = false;
  double best_targeted = -1;
  best.accuracy = best.rejected_unknown = -1;
  const std::vector<double> no_fillers = {0.0};
  const auto& filler_rejections = with_fillers ? settings.filler_rejections : no_fillers;
  for (const double filler : filler_rejections)
    for (const int cohort : settings.confidence_cohorts)
      for (const double weight : settings.template_weights) {
        std::vector<std::pair<bool, Choice>> known;
        std::vector<Choice> unknown;
        long right_without_rejection = 0;
        std::vector<double> known_scores;
        // A filler nearer than the chosen word rejects whatever the thresholds say, so those
        // utterances are marked rejected by giving them an infinite score.
        const auto filler_rejects = [&](const Choice& c, double filler_distance) {
          return filler > 0 && filler * filler_distance < c.template_distance;
        };
        for (size_t u = 0; u < v.known.size(); ++u) {
          const auto& [right, scores] = v.known[u];
          Choice c = choose(scores, weight, cohort);
          right_without_rejection += c.word == right;
          known_scores.push_back(c.score);
          if (filler_rejects(c, v.known_filler[u]))
            c.score = std::numeric_limits<double>::infinity();
          known.push_back({c.word == right, c});
        }
        for (size_t u = 0; u < v.unknown.size(); ++u) {
          Choice c = choose(v.unknown[u], weight, cohort);
          if (filler_rejects(c, v.unknown_filler[u]))
            c.score = std::numeric_limits<double>::infinity();
          unknown.push_back(c);
        }
        std::vector<char> unknown_rejected(unknown.size());
        std::sort(known_scores.begin(), known_scores.end());
        std::vector<double> thresholds = {std::numeric_limits<double>::max()};
        for (int q = 40; q <= 100 && !known_scores.empty(); ++q)
          thresholds.push_back(
              known_scores[static_cast<size_t>(q / 100.0 * double(known_scores.size() - 1))]);
        for (const double threshold : thresholds)
          for (int step = 0; step <= 80; ++step) {
            const double confidence = 0.005 * step;
            const auto accepted = [&](const Choice& c) {
              return c.score <= threshold && (confidence == 0 || c.confidence >= confidence);
            };
            long right = 0, rejected = 0;
            for (const auto& [correct, c] : known) right += correct && accepted(c);
            for (size_t u = 0; u < unknown.size(); ++u)
              rejected += unknown_rejected[u] = !accepted(unknown[u]);
            // Unknown utterances without speech are rejected too.
            rejected += v.unknown_count - static_cast<long>(unknown.size());
            const double accuracy = fraction(right, v.known_count);
            const double rejected_unknown = fraction(rejected, v.unknown_count);
            const double worst_accent = worst_accent_rejection(v, unknown_rejected);
            // The share the target is asked of, which a rule short of it raises first.
            const double targeted =
                settings.rejection_in_every_accent ? worst_accent : rejected_unknown;
            const bool reaches = targeted >= settings.unknown_rejection;
            const bool better =
                reaches != best_reaches ? reaches
                : reaches               ? accuracy > best.accuracy || (accuracy == best.accuracy &&
                                                         rejected_unknown > best.rejected_unknown)
                                        : targeted > best_targeted ||
                                (targeted == best_targeted && accuracy > best.accuracy);
            if (!better) continue;
            best_reaches = reaches;
            best_targeted = targeted;
            best = {weight,      threshold,        confidence,
                    filler,      cohort,           {},
                    accuracy,    rejected_unknown, fraction(right_without_rejection, v.known_count),
                    worst_accent};
          }
      }
  return best;
}

// Chooses the word by prediction error and template distance (RecognitionSettings::
// template_weight) and rejects by a quantile of the training utterances' combined scores.
void set_combined_rejection(SpeechModel& model, FeatureExtractor& extractor,
                            const std::vector<Utterance>& training,
                            const EvaluationSettings& settings) {
  auto& recognition = model.recognition();
  recognition.template_weight = settings.template_weight;
  recognition.combined_rejection = 0;
  if (settings.template_weight == 0 || settings.combined_rejection_quantile <= 0) return;
  if (model.templates().empty())
    throw std::invalid_argument(
        "a template weight needs the template test: set a template margin above 0");
  std::vector<Eigen::MatrixXd> known;
  for (const Utterance& u : training)
    if (const auto patterns = extractor.temporal_patterns(u.samples)) known.push_back(*patterns);
  recognition.combined_rejection =
      combined_score_quantile(model, known, settings.combined_rejection_quantile);
}

// The smallest distance between two words' learned PBs: how far apart /speech/pb puts them.
double smallest_pb_separation(const SpeechModel& model) {
  double smallest = std::numeric_limits<double>::infinity();
  const auto& pbs = model.word_pbs();
  for (size_t a = 0; a < pbs.size(); ++a)
    for (size_t b = a + 1; b < pbs.size(); ++b)
      smallest = std::min(smallest, (pbs[a] - pbs[b]).norm());
  return smallest;
}

// The model trained on the training voices (or the fitting voices alone). With frequency
// warps, a first SOM trained on the unwarped spectra chooses each training utterance's warp,
// and the model is trained on the warped ones (one step of the usual iterative VTLN).
TrainedSpeech train_on(const CorpusSplit& split, FeatureExtractor& extractor,
                       const Vocabulary& vocabulary, const EvaluationSettings& settings,
                       nn::Rng& rng) {
  const bool fitting_only =
      settings.validation.enabled() && settings.validation.train_on_fitting_voices_only;
  const std::vector<Utterance>& utterances = fitting_only ? split.fit : split.training;
  if (settings.features.warps.size() > 1) {
    TrainingSettings som_only = settings.training;
    som_only.epochs = 0;
    som_only.template_margin = 0;
    const TrainedSpeech unwarped =
        train_speech_model(training_patterns(utterances, extractor, settings.prototype_groups),
                           vocabulary.labels, settings.features, som_only, rng);
    extractor.choose_warp_by(unwarped.model.som_fit_criterion());
  }
  return train_speech_model(training_patterns(utterances, extractor, settings.prototype_groups),
                            vocabulary.labels, settings.features, settings.training, rng);
}

}  // namespace

std::string prototype_group(const std::string& voice, const std::string& prototype_groups) {
  if (prototype_groups == "word") return "";
  if (prototype_groups == "voice") return voice;
  const CorpusVoice v = parse_voice(voice);
  if (prototype_groups == "accent") return v.accent;
  if (prototype_groups == "variant") return v.variant;
  if (prototype_groups == "gender") return v.variant.substr(0, 1);
  throw std::invalid_argument("prototype groups '" + prototype_groups +
                              "': use word, accent, variant, gender or voice");
}

bool VoiceSplit::held_out(const std::string& voice) const {
  const CorpusVoice v = parse_voice(voice);
  return contains(test_accents, v.accent) || contains(test_variants, v.variant);
}

EvaluationReport evaluate_speech(const std::filesystem::path& corpus, const Vocabulary& vocabulary,
                                 const EvaluationSettings& settings, nn::Rng& rng,
                                 const std::filesystem::path& model_out) {
  if (!(settings.validation.unknown_rejection >= 0 && settings.validation.unknown_rejection <= 1))
    throw std::invalid_argument(
        "validation_unknown_rejection (--validation-unknown-rejection) is a share of unknown "
        "words from 0 to 1, not " +
        std::to_string(settings.validation.unknown_rejection));
  if (settings.validation.leave_one_accent_out &&
      (!settings.validation.accents.empty() || settings.validation.train_on_fitting_voices_only))
    throw std::invalid_argument(
        "leaving one accent out (validation_leave_one_accent_out, "
        "--validation-leave-one-accent-out) takes every training accent in turn: give no "
        "validation accents (validation variants add a fold), nor train on fitting voices only");
  if (settings.validation.rejection_in_every_accent && !settings.validation.enabled())
    throw std::invalid_argument(
        "validation_rejection_per_accent (--validation-rejection-per-accent) needs validation "
        "voices: set validation_accents or validation_variants");
  if (settings.validation.rejection_verifier &&
      (!settings.validation.enabled() || settings.training.template_margin <= 0))
    throw std::invalid_argument(
        "a rejection verifier (rejection_verifier, --rejection-verifier) is fitted on validation "
        "voices' scores: set validation accents or variants (or leave one accent out) and a "
        "template margin above 0");
  if (!(settings.validation.verifier_ridge > 0 && settings.validation.verifier_ridge < 1e6) ||
      (settings.validation.verifier_word_terms && !settings.validation.rejection_verifier))
    throw std::invalid_argument(
        "rejection_verifier_ridge (--rejection-verifier-ridge) must be above 0 and below 1e6, "
        "and rejection_verifier_word_terms (--rejection-verifier-word-terms) needs a rejection "
        "verifier (rejection_verifier, --rejection-verifier 1)");
  if (!(settings.template_metric.step_cap >= 0 && settings.template_metric.step_cap < 1e6))
    throw std::invalid_argument(
        "template_step_cap (--template-step-cap) is 0 (uncapped) or the most a step's values "
        "may differ by, above 0 and below 1e6, not " +
        std::to_string(settings.template_metric.step_cap));
  for (const double filler : settings.validation.filler_rejections)
    if (!(filler >= 0 && filler < 100))
      throw std::invalid_argument(
          "filler rejections (--validation-filler-rejections) are factors from 0 (none) to under "
          "100, not " +
          std::to_string(filler));
  for (const int cohort : settings.validation.confidence_cohorts)
    if (cohort < 1 || cohort > 1000)
      throw std::invalid_argument("confidence cohorts must be 1 to 1000 words, not " +
                                  std::to_string(cohort));
  if (!settings.ensemble_members.empty() &&
      (settings.trained_model.empty() || !settings.validation.enabled() ||
       settings.training.template_margin <= 0))
    throw std::invalid_argument(
        "ensemble members are added to an evaluated model (--evaluate) and need validation "
        "voices and a template margin to choose the rule with");
  const CorpusSplit split = split_corpus(corpus, vocabulary, settings);
  if (settings.use_fillers &&
      (split.fillers.empty() || (settings.validation.enabled() && split.fit_fillers.empty())))
    throw std::runtime_error(
        corpus.string() +
        ": fillers (fillers, --fillers) need the vocabulary's fillers in "
        "the training voices' recordings: make the corpus with speech_corpus --fillers 1");
  if (settings.use_fillers && settings.training.template_margin <= 0)
    throw std::invalid_argument("fillers need the template test: set a template margin above 0");
  std::optional<SpeechModel> given;
  if (!settings.trained_model.empty()) given = load_speech_model(settings.trained_model);
  if (given && settings.without_members) given->members().clear();
  prototype_group("en-gb+m1-s160-p50", settings.prototype_groups);  // a bad setting fails first
  try {
    prototype_group("en-gb+m1-s160-p50", settings.template_groups);
  } catch (const std::invalid_argument&) {
    throw std::invalid_argument("template groups '" + settings.template_groups +
                                "': use word, accent, variant, gender or voice");
  }
  // Warps given for a model trained without them: its training voices stay unwarped, and a
  // new utterance is warped to match them.
  const bool warps_added =
      given && given->features().warps.size() <= 1 && settings.features.warps.size() > 1;
  if (!settings.ensemble_members.empty()) {
    if (warps_added)
      throw std::invalid_argument(
          "ensemble members need a model trained with its warps, not warps added at hearing");
    for (const auto& path : settings.ensemble_members) {
      try {
        given->add_member(load_speech_model(path));
      } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(path.string() + ": " + e.what());
      }
    }
  }
  if (warps_added) given->set_warps(settings.features.warps, settings.features.warp_by_templates);
  // Template cepstra given for a model heard without them: its SOM and RNNPB hear as before.
  if (given && settings.features.template_cepstra > 0) {
    const FeatureConfig& f = settings.features;
    given->set_template_cepstra(f.template_cepstra, f.template_energy_weight,
                                f.template_delta_weight);
    for (SpeechModel& member : given->members())
      member.set_template_cepstra(f.template_cepstra, f.template_energy_weight,
                                  f.template_delta_weight);
  }
  const FeatureConfig& front_end = given ? given->features() : settings.features;
  if (settings.template_metric.features == TemplateFeatures::Cepstra &&
      front_end.template_cepstra == 0)
    throw std::invalid_argument(
        "cepstral templates (template_features cepstra, --template-features cepstra) need "
        "template cepstra: set template_cepstra (--template-cepstra), e.g. 13 for c0 to c12");
  check_template_projection(settings, front_end);
  FeatureExtractor extractor(front_end);
  auto trained =
      given ? TrainedSpeech{*given, {}} : train_on(split, extractor, vocabulary, settings, rng);
  // How training utterances are heard (templates, bounds), and how new ones are.
  const auto hear_training = [&] {
    extractor.choose_warp_by(warps_added ? FeatureExtractor::WarpCriterion()
                                         : trained.model.som_fit_criterion());
  };
  const auto hear_new = [&] { extractor.choose_warp_by(trained.model.warp_criterion()); };
  hear_training();
  if (trained.model.labels() != vocabulary.labels)
    throw std::runtime_error(settings.trained_model.string() + ": not a model of the '" +
                             vocabulary.name + "' vocabulary");
  if (settings.recognition_feedback >= 0)
    trained.model.recognition().feedback = settings.recognition_feedback;
  if (settings.rejection_scale != 1.0) {
    auto& r = trained.model.recognition();
    r.rejection_error *= settings.rejection_scale;
    for (double& t : r.word_rejection_error) t *= settings.rejection_scale;
  }
  const bool validating = settings.validation.enabled();
  const bool default_metric = settings.template_metric.band == 0 &&
                              settings.template_metric.neighbours == 1 &&
                              settings.template_metric.step_cap == 0;
  const bool leaving_accents_out = settings.validation.leave_one_accent_out;
  if ((given || validating || settings.template_groups != "word" || !default_metric) &&
      settings.training.template_margin > 0 && !leaving_accents_out)
    fit_all_templates(trained.model, extractor, validating ? split.fit : split.training,
                      validating ? split.fit_fillers : split.fillers, vocabulary.labels, settings,
                      hear_training);
  if (settings.use_fillers && !leaving_accents_out)
    fit_fillers(trained.model, extractor, validating ? split.fit_fillers : split.fillers);
  RuleChoice chosen;
  std::optional<ValidationScores> validation_scored;
  // Validation without the template test measures the front end's bounds alone.
  if (leaving_accents_out && settings.training.template_margin > 0) {
    validation_scored = leave_one_accent_out_scores(
        trained.model, extractor, split, vocabulary.labels, settings, hear_training, hear_new);
    hear_new();
  } else if (validating && !trained.model.templates().empty()) {
    hear_new();
    validation_scored = validation_scores(trained.model, extractor, split);
  }
  if (validation_scored) {
    chosen = settings.validation.rejection_verifier
                 ? choose_verifier_on_validation(*validation_scored, settings.validation)
                 : choose_rule_on_validation(*validation_scored, settings.validation,
                                             trained.model.templates().has_fillers());
    hear_training();
    auto& r = trained.model.recognition();
    r.template_weight = chosen.template_weight;
    r.combined_rejection = chosen.combined_rejection;
    r.confidence_rejection = chosen.confidence_rejection;
    r.confidence_cohort = chosen.confidence_cohort;
    r.filler_rejection = chosen.filler_rejection;
    r.verifier = chosen.verifier;
    // The rule's figures are relative to each word's reach, which is refitted with the
    // templates, so they carry over to templates of all the training voices.
    if (settings.validation.refit_on_all_training_voices || leaving_accents_out) {
      fit_all_templates(trained.model, extractor, split.training, split.fillers, vocabulary.labels,
                        settings, hear_training);
      if (settings.use_fillers) fit_fillers(trained.model, extractor, split.fillers);
    }
  } else if (settings.template_weight >= 0) {
    set_combined_rejection(trained.model, extractor, split.training, settings);
  }
  if (!model_out.empty()) nn::save_model(model_out, trained.model);
  hear_new();
  const int rate = settings.features.sample_rate;
  const Scores known = score(trained.model, extractor, split.test_known, rate, 0, nullptr);
  const Scores trained_voices = score(trained.model, extractor, split.training, rate, 0, nullptr);
  const Scores unknown = score(trained.model, extractor, split.test_unknown, rate, 0, nullptr);
  const Scores noisy =
      score(trained.model, extractor, split.test_known, rate, settings.snr_db, &rng);
  const long noise_rejected =
      noise_rejections(trained.model, extractor, settings.noise_clips, rate, rng);

  if (!settings.scores_csv.empty())
    write_scores_csv(settings.scores_csv,
                     {{"known", &known}, {"unknown", &unknown}, {"training", &trained_voices}});
  if (!settings.scores_csv.empty() && validation_scored)
    append_validation_scores_csv(settings.scores_csv, *validation_scored, vocabulary.labels.size());
  EvaluationReport report{{}, trained.record, vocabulary.labels};
  auto& m = report.metrics;
  m["utterances"] = static_cast<double>(known.count + unknown.count);
  m["training_utterances"] = static_cast<double>(split.training.size());
  m["training_voices"] = static_cast<double>(split.training_voices.size());
  m["test_voices"] = static_cast<double>(split.test_voices.size());
  m["accuracy"] = fraction(known.correct, known.count);
  if (!settings.listed_voices.empty()) {
    const auto [accuracy, without] = listed_voices_accuracy(known, settings.listed_voices);
    m["accuracy_listed_voices"] = accuracy;
    m["accuracy_listed_voices_without_rejection"] = without;
  }
  m["accuracy_training_voices"] = fraction(trained_voices.correct, trained_voices.count);
  hear_training();
  for (const int band : settings.bound_bands)
    report_bounds(
        m, "", trajectory_bounds(trained.model, extractor, split.training, split.test_known, band),
        band);
  m["accuracy_without_rejection"] = fraction(known.nearest_correct, known.count);
  m["accuracy_nearest_inferred_pb"] = fraction(known.nearest_pb_correct, known.count);
  m["rejected_known_fraction"] = fraction(known.rejected, known.count);
  m["rejected_unknown_fraction"] = fraction(unknown.rejected, unknown.count);
  // How far one corpus's held-out voices pin the two goals' figures down (95 %, exact).
  const FractionInterval heard = exact_interval(known.correct, known.count);
  const FractionInterval rejected = exact_interval(unknown.rejected, unknown.count);
  m["accuracy_ci95_low"] = heard.low, m["accuracy_ci95_high"] = heard.high;
  m["rejected_unknown_fraction_ci95_low"] = rejected.low;
  m["rejected_unknown_fraction_ci95_high"] = rejected.high;
  m["rejected_noise_fraction"] = fraction(noise_rejected, settings.noise_clips);
  m["accuracy_at_snr_db"] = settings.snr_db;
  m["accuracy_in_noise"] = fraction(noisy.correct, noisy.count);
  m["som_feature_performance"] = trained.record.som_feature_performance;
  if (!trained.record.epoch_error.empty())
    m["rnnpb_final_square_error"] = trained.record.epoch_error.back();
  m["ms_per_second_of_audio"] = 1000 * known.recognition_seconds / known.audio_seconds;
  m["som_training_seconds"] = trained.record.som_seconds;
  m["rnnpb_training_seconds"] = trained.record.rnnpb_seconds;
  m["rejection_error"] = trained.model.recognition().rejection_error;
  m["smallest_pb_separation"] = smallest_pb_separation(trained.model);
  m["pb_prototypes"] = static_cast<double>(trained.model.prototypes().size());
  if (!trained.model.templates().empty())
    for (const double factor : {0.8, 1.0, 1.25, 1.5, 2.0}) {
      const auto [accuracy, rejected] = template_trade_off(known, unknown, factor);
      char key[64];
      std::snprintf(key, sizeof key, "template_reach_x%.2f_accuracy", factor);
      m[key] = accuracy;
      std::snprintf(key, sizeof key, "template_reach_x%.2f_rejected_unknown", factor);
      m[key] = rejected;
    }
  m["template_weight"] = trained.model.recognition().template_weight;
  m["confidence_rejection"] = trained.model.recognition().confidence_rejection;
  m["confidence_cohort"] = trained.model.recognition().confidence_cohort;
  m["template_band"] = trained.model.templates().metric().band;
  m["template_step_cap"] = trained.model.templates().metric().step_cap;
  m["template_neighbours"] = trained.model.templates().metric().neighbours;
  if (validating) {
    // The same bound among the training voices: validation utterances against the fitting
    // voices' trajectories, to choose a front end without looking at the held-out voices.
    for (const int band : leaving_accents_out ? std::vector<int>{} : settings.bound_bands)
      report_bounds(
          m, "validation_",
          trajectory_bounds(trained.model, extractor, split.fit, split.validation_known, band),
          band);
    m["validation_accuracy"] = chosen.accuracy;
    m["validation_rejected_unknown_fraction"] = chosen.rejected_unknown;
    m["validation_worst_accent_rejected_unknown_fraction"] = chosen.worst_accent_rejected_unknown;
    m["validation_rejection_per_accent"] = settings.validation.rejection_in_every_accent;
    m["validation_accuracy_without_rejection"] = chosen.accuracy_without_rejection;
    m["validation_utterances"] =
        validation_scored
            ? static_cast<double>(validation_scored->known_count + validation_scored->unknown_count)
            : static_cast<double>(split.validation_known.size() + split.validation_unknown.size());
    m["validation_leave_one_accent_out"] = leaving_accents_out;
    // Rejection groups: the accents, and the fold of validation variants when there is one.
    m["validation_rejection_groups"] =
        validation_scored ? static_cast<double>(validation_scored->unknown_accent_count.size())
                          : 0.0;
    m["fit_utterances"] = static_cast<double>(split.fit.size());
    m["validation_fold_fit_utterances"] =
        validation_scored ? static_cast<double>(validation_scored->fold_fit_utterances) : 0.0;
  }
  m["template_means"] = static_cast<double>(trained.model.templates().means());
  m["template_delta_weight"] = trained.model.features().template_delta_weight;
  m["filler_templates"] = static_cast<double>(trained.model.templates().fillers());
  m["filler_rejection"] = trained.model.recognition().filler_rejection;
  m["rejection_verifier"] = trained.model.recognition().verifier.empty() ? 0 : 1;
  m["rejection_verifier_word_terms"] = trained.model.recognition().verifier.word_terms();
  m["template_projection_dimensions"] =
      static_cast<double>(trained.model.template_projection().output_columns());
  m["template_projection_phoneme_classes"] =
      static_cast<double>(phoneme_names(split, settings).size());
  m["rejected_by_filler_known_fraction"] = fraction(known.rejected_by_filler, known.count);
  m["rejected_by_filler_unknown_fraction"] = fraction(unknown.rejected_by_filler, unknown.count);
  m["combined_rejection"] = trained.model.recognition().combined_rejection;
  if (const double weight = trained.model.recognition().template_weight; weight > 0)
    for (const double quantile : {0.8, 0.9, 0.95, 0.99}) {
      const auto [accuracy, rejected] =
          combined_rejection_trade_off(trained_voices, known, unknown, weight, quantile);
      char key[80];
      std::snprintf(key, sizeof key, "combined_rejection_q%.2f_accuracy", quantile);
      m[key] = accuracy;
      std::snprintf(key, sizeof key, "combined_rejection_q%.2f_rejected_unknown", quantile);
      m[key] = rejected;
    }
  if (!trained.model.templates().empty())
    for (const double weight : {0.0, 0.25, 0.5, 1.0, 2.0, 4.0, 8.0, 16.0, 64.0, 1e6}) {
      char key[80];
      std::snprintf(key, sizeof key, "template_weight_%g_accuracy_without_rejection", weight);
      m[key] = accuracy_at_template_weight(known, weight, known.count);
      std::snprintf(key, sizeof key, "template_weight_%g_training_voices", weight);
      m[key] = accuracy_at_template_weight(trained_voices, weight, trained_voices.count);
    }
  return report;
}

}  // namespace cubsim::speech
