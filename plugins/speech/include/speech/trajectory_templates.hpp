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
#include <vector>

namespace cubsim::speech {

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
  static TrajectoryTemplates fit_groups(
      const std::vector<std::vector<std::vector<nn::Sequence>>>& by_word_group, double quantile,
      double margin);

  bool empty() const { return means_.empty(); }
  size_t means() const { return means_.size(); }
  // Root mean square distance to the word's mean trajectory over its reach: above 1 is
  // further than the word's own utterances lie.
  double relative_distance(const nn::Sequence& trajectory, size_t word) const;
  void scale_reach(double factor);

  void save(StateWriter& out) const;
  static TrajectoryTemplates load(StateReader& in);

 private:
  std::vector<nn::Sequence> means_;
  std::vector<size_t> word_of_;  // the word of each mean (file version 5; before, one per word)
  std::vector<double> reach_;    // per word
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_TRAJECTORY_TEMPLATES_HPP
