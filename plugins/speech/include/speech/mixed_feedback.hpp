// The RNNPB run with its own predictions fed back (Tani's closed loop), mixed with the heard
// trajectory: the input at step t is (1 - feedback) * x(t) + feedback * x^(t), where x^(t) is
// the prediction made at step t - 1.
//
// Why: SOM trajectories change little from one pattern to the next, so with the heard x(t) as
// input (feedback 0, teacher forcing) the network predicts x(t+1) well from x(t) alone and the
// PB carries little of the word. Fed back its own predictions, the network must carry the
// word's shape in the PB and the context, so each word's PB comes to generate that word.
// Gradients are back-propagated through time along the feedback path too.
#ifndef CUBSIM_SPEECH_MIXED_FEEDBACK_HPP
#define CUBSIM_SPEECH_MIXED_FEEDBACK_HPP

#include <cubsim/nn/rnnpb.hpp>

namespace cubsim::speech {

// 0.5 * summed squared error, with weight and PB gradients, at the given feedback in [0, 1].
nn::RnnpbGradient mixed_feedback_gradient(const nn::Rnnpb& net, const nn::Sequence& sequence,
                                          const Eigen::VectorXd& pb, double feedback);

// Mean squared prediction error per predicted value.
double mixed_feedback_error(const nn::Rnnpb& net, const nn::Sequence& sequence,
                            const Eigen::VectorXd& pb, double feedback);

// The PB that best explains `sequence` with the weights fixed: gradient descent on the
// sigmoid's internal value from `start`.
Eigen::VectorXd infer_pb(const nn::Rnnpb& net, const nn::Sequence& sequence,
                         const Eigen::VectorXd& start, int iterations, double rate,
                         double feedback);

}  // namespace cubsim::speech

#endif  // CUBSIM_SPEECH_MIXED_FEEDBACK_HPP
