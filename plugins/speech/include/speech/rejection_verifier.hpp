// Beyond the thesis (speech model file version 13): whether to accept the word a recognition
// chose, decided by a logistic regression over what the utterance's scores say about it, fitted
// on validation voices to tell known words heard right from unknown words.
//
// Why: the thresholds before it (on the chosen word's score, on its margin over the cohort, on
// the nearest filler) each cut one score apart, and a rule is their conjunction. A known word in
// an unfamiliar accent lies far from every template, as an unknown word does, but not in the
// same way on every score at once; a weighted sum of the scores' logarithms draws one boundary
// across all of them.
#ifndef CUBSIM_SPEECH_REJECTION_VERIFIER_HPP
#define CUBSIM_SPEECH_REJECTION_VERIFIER_HPP

#include <Eigen/Core>
#include <cubsim/state.hpp>
#include <vector>

namespace cubsim::speech {

// What a recognition's scores say about the chosen word.
struct RecognitionEvidence {
  double chosen = 0;             // the chosen word's combined score
  double runner_up = 0;          // the next word's
  double cohort = 0;             // the mean of the next cohort's (the confidence's reference)
  double template_distance = 0;  // the chosen word's template distance
  double filler_distance = 0;    // the nearest filler's (infinity without fillers)
  double error = 0;              // the chosen word's prediction error over its threshold
  int word = -1;                 // the chosen word's index in the vocabulary
  // Their logarithms and ratios, the verifier's inputs; empty when a score is not finite
  // (a trajectory no template can be compared with), which the verifier rejects.
  Eigen::VectorXd features() const;
};

class RejectionVerifier {
 public:
  static constexpr int kFeatures = 6;
  RejectionVerifier() = default;  // none: the thresholds decide

  // Fitted by Newton's method on the log-likelihood, with `ridge` on the standardised
  // features' weights; `accept` are known words heard right, `reject` unknown ones. The
  // threshold starts at 0 (even odds). Throws without evidence of both kinds.
  // Beyond the thirteenth round (file version 15): with `words` above 0, the inputs also hold
  // which of the vocabulary's `words` was chosen (one input per word, 1 for the chosen one),
  // standardised and shrunk as the others: a bias per word. Why: the words to reject are heard
  // as some words far more often than as others (tree and river as green), and a known word
  // that no unknown one resembles can be accepted further from its templates.
  static RejectionVerifier fit(const std::vector<RecognitionEvidence>& accept,
                               const std::vector<RecognitionEvidence>& reject, double ridge = 0.01,
                               int words = 0);

  bool empty() const { return weights_.size() == 0; }
  int word_terms() const { return words_; }
  // Log-odds that the evidence is of a known word heard right; -infinity for evidence without
  // features.
  double log_odds(const RecognitionEvidence& evidence) const;
  bool accepts(const RecognitionEvidence& evidence) const {
    return log_odds(evidence) > threshold_;
  }
  double threshold() const { return threshold_; }
  void set_threshold(double threshold) { threshold_ = threshold; }

  void save(StateWriter& out) const;
  static RejectionVerifier load(StateReader& in);

 private:
  // The evidence's features, followed by the chosen word's indicator when fitted with words;
  // empty without features or with a word out of range.
  Eigen::VectorXd inputs(const RecognitionEvidence& evidence) const;

  Eigen::VectorXd mean_, scale_, weights_;
  int words_ = 0;
  double bias_ = 0, threshold_ = 0;
};

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_REJECTION_VERIFIER_HPP
