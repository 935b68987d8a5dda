// A second test for rejecting unknown words, beside the RNNPB's prediction error: each word's
// mean SOM trajectory over its training utterances, and how far from it those utterances lie
// (the `quantile` of their distances times a margin, the word's "reach"). A heard trajectory
// further from the recognised word's mean than that word's reach is rejected.
//
// Why a separate test: the RNNPB predicts unknown phrases about as well as known ones (both
// roughly), so its error does not separate them; the distance to a word's mean trajectory
// measures how unlike that word the sound is, whatever the network makes of it.
#ifndef CUBSIM_SPEECH_TRAJECTORY_TEMPLATES_HPP
#define CUBSIM_SPEECH_TRAJECTORY_TEMPLATES_HPP

#include <cubsim/nn/rnnpb.hpp>
#include <cubsim/state.hpp>
#include <string>
#include <vector>

namespace cubsim::speech {

// Root mean square distance between two trajectories, their steps paired along the cheapest
// monotone alignment that stays within `band` steps of the diagonal (dynamic time warping, a
// step off the diagonal repeats a point, so its distance counts again); band 0 pairs them
// position by position. Voices speak at different rates, and a word said faster reaches each
// sound a step or two earlier. Infinity for trajectories of different widths or lengths
// further apart than the band. With `step_cap` above 0 (TemplateMetric::step_cap), no step
// counts more than a step whose every value differs by `step_cap`.
double trajectory_distance(const nn::Sequence& a, const nn::Sequence& b, int band,
                           double step_cap = 0);

// What a template holds (beyond the thesis, speech model file version 9): the SOM trajectory
// (20 steps of the 2-D position of the most active units), or the band patterns the SOM is fed
// (20 steps of 24 log band energies). The 2-D trajectory keeps only where on the map each sound
// falls; the patterns keep the whole spectral envelope, so words that the map folds onto one
// path stay apart. Or (version 10) the patterns' cepstra with the loudness
// (FeatureConfig::template_cepstra), which the standardised patterns drop.
enum class TemplateFeatures : int32_t { SomTrajectory = 0, BandPatterns = 1, Cepstra = 2 };

// "trajectory", "patterns" or "cepstra"; throws naming the choices otherwise.
TemplateFeatures parse_template_features(const std::string& name);
const char* template_features_name(TemplateFeatures features);

// How a trajectory's distance to a word is measured (beyond the thesis).
struct TemplateMetric {
  int band = 0;        // trajectory_distance's band
  int neighbours = 1;  // the mean of the distances to the word's `neighbours` nearest means
  TemplateFeatures features = TemplateFeatures::SomTrajectory;
  // When fitting: every word gets the mean of the words' reaches, so that a heard utterance's
  // nearest word is its nearest template, not the one whose own voices lie furthest apart.
  // Kept in the model only as the reaches it gives.
  bool shared_reach = false;
  // Beyond the sixteenth round (file version 16): above 0, a step of the alignment costs at
  // most what a step whose every value differs by `step_cap` costs (a root mean square per
  // value; the projected cepstra differ by about 1 within a word's step). Why: a new accent
  // says a word with one sound of its own (the Caribbean voices' "bottle" ends in a full
  // vowel and an l), and that sound's steps, far from every template, outweigh the steps
  // that match; capped, they count as a mismatch, however far.
  double step_cap = 0;
};

class TrajectoryTemplates {
 public:
  TrajectoryTemplates() = default;  // no templates: the test passes everything

  // `by_word[w]` holds word w's training trajectories, all of one shape; throws when a word
  // has none.
  static TrajectoryTemplates fit(const std::vector<std::vector<nn::Sequence>>& by_word,
                                 double quantile, double margin);
  // Beyond one mean per word: `by_word_group[w][g]` holds the trajectories of word w from one
  // group of training voices, and each group has its own mean; a trajectory's distance to a
  // word is to the nearest of the word's means, its reach the quantile of the word's
  // utterances' distances to their own group's mean.
  // With several groups, an utterance's distance for the reach leaves its own group's mean out
  // (what a voice of an unheard group meets); with one group it is to the word's mean.
  static TrajectoryTemplates fit_groups(
      const std::vector<std::vector<std::vector<nn::Sequence>>>& by_word_group, double quantile,
      double margin, TemplateMetric metric = {});

  bool empty() const { return means_.empty(); }
  size_t means() const { return means_.size(); }
  // Beyond the thesis (speech model file version 11): trajectories of other words (fillers,
  // Vocabulary::fillers), each its own template, measured against the mean of the words'
  // reaches, so that an utterance nearer a filler than to the word it sounds most like can be
  // rejected. Replaces any fillers held before; throws on a trajectory of another width.
  void set_fillers(const std::vector<nn::Sequence>& fillers);
  bool has_fillers() const { return has_fillers_; }
  size_t fillers() const { return has_fillers_ ? means_of_word_.back().size() : 0; }
  // relative_distance to the nearest filler; infinity without fillers.
  double filler_distance(const nn::Sequence& trajectory) const;
  // Root mean square distance to the word's mean trajectory over its reach: above 1 is
  // further than the word's own utterances lie.
  double relative_distance(const nn::Sequence& trajectory, size_t word) const;
  void scale_reach(double factor);
  const TemplateMetric& metric() const { return metric_; }

  void save(StateWriter& out) const;
  static TrajectoryTemplates load(StateReader& in);

 private:
  std::vector<nn::Sequence> means_;
  std::vector<size_t> word_of_;  // the word of each mean (file version 5; before, one per word)
  std::vector<double> reach_;    // per word
  // The indices of each word's means, so that a word's distance searches its own alone.
  std::vector<std::vector<size_t>> means_of_word_;
  std::vector<std::vector<double>> flat_means_;  // each mean step by step, as aligned
  void index_means_by_word();
  // Fitted templates are held as the file stores them (32-bit floats, version 11), so that a
  // saved model hears exactly as the one fitted.
  void round_to_stored_precision();
  TemplateMetric metric_;  // file version 6; before, position by position, one mean
  // File version 11: the last entry of reach_ (and word index) belongs to the fillers.
  bool has_fillers_ = false;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_TRAJECTORY_TEMPLATES_HPP
