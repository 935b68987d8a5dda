// How sure a measured fraction is: the exact (Clopper-Pearson) interval of a share of successes
// in a finite number of trials, from Boost.Math's binomial distribution.
//
// Why: the held-out figures are fractions of a few hundred utterances (640 known words, 320
// unknown ones for the words), so one utterance moves them by 0.002-0.003, and whether a
// figure clears its goal by 0.003 says less than the interval it lies in.
#ifndef CUBSIM_SPEECH_FRACTION_INTERVAL_HPP
#define CUBSIM_SPEECH_FRACTION_INTERVAL_HPP

namespace cubsim::speech {

struct FractionInterval {
  double low = 0, high = 1;
};

// The interval holding the true share with probability `confidence` (0.95: 2.5 % on either
// side); {0, 1} for no trials. Throws std::invalid_argument for successes outside 0..trials
// or a confidence outside (0, 1).
FractionInterval exact_interval(long successes, long trials, double confidence = 0.95);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_FRACTION_INTERVAL_HPP
