// Beyond the thesis (speech model file version 12): a linear map of the features the templates
// compare, fitted by linear discriminant analysis over the training voices. Every step of every
// training utterance is one sample of its class, (word, step); the map makes the spread within
// the classes, which is what voices and accents add to a word's sound, the same in every
// direction and as small as the spread between the classes allows, so that the templates'
// Euclidean distances weigh least what voices differ in most.
//
// Why: the cepstra differ between voices far more in some directions than in others (the
// low coefficients follow the speaker's vocal tract as much as the word), and a plain
// distance weighs them all alike.
#ifndef CUBSIM_SPEECH_TEMPLATE_PROJECTION_HPP
#define CUBSIM_SPEECH_TEMPLATE_PROJECTION_HPP

#include <cubsim/nn/rnnpb.hpp>
#include <cubsim/state.hpp>
#include <vector>

namespace cubsim::speech {

class TemplateProjection {
 public:
  TemplateProjection() = default;  // none: features pass unchanged

  // `by_word[w]` holds word w's training template inputs, all of one shape (steps x
  // features). Keeps the `dimensions` most discriminant directions (1 to the feature count);
  // `regularisation` (0 to 1) adds that share of the mean within-class variance to every
  // direction, so that a direction the training voices never vary in is not blown up.
  // Throws for a word without utterances, mixed shapes, or out-of-range settings.
  static TemplateProjection fit(const std::vector<std::vector<nn::Sequence>>& by_word,
                                int dimensions, double regularisation);
  // The same over any classes: row i of `rows` (one step's features) is a sample of class
  // labels[i], 0 to classes - 1; e.g. the phoneme said at that step (phoneme_alignment.hpp),
  // so that the map keeps what tells sounds apart in any word, not only the vocabulary's.
  // Throws for labels out of range or of fewer than two classes, or out-of-range settings.
  static TemplateProjection fit_labelled(const Eigen::MatrixXd& rows,
                                         const std::vector<int>& labels, int classes,
                                         int dimensions, double regularisation);

  bool empty() const { return map_.size() == 0; }
  Eigen::Index input_columns() const { return map_.rows(); }
  Eigen::Index output_columns() const { return map_.cols(); }
  // Each step (row) mapped; the input unchanged when empty. Throws for another width.
  nn::Sequence apply(const nn::Sequence& input) const;

  void save(StateWriter& out) const;
  static TemplateProjection load(StateReader& in);

 private:
  Eigen::MatrixXd map_;  // input_columns x output_columns, held as stored (32-bit floats)
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_TEMPLATE_PROJECTION_HPP
