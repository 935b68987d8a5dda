// Neural modelling fields (Perlovsky 2001) as the thesis uses them (section 4.3):
//   similarity   l(i|k) = prod_e (2 pi s_ke^2)^(-1/2) exp(-(S_ke - O_ie)^2 / (2 s_ke^2))
//   association  f(k|i) = l(i|k) / sum_k' l(i|k')
//   dynamics     dS_ke/dt = -sum_i f(k|i) (S_ke - O_ie) / s_ke^2
//   fuzziness    s_ke^2(t) = sigma_a^2 exp(-alpha t) + sigma_b^2, t counted from the step at
//                which feature e was added.
// Only the features added so far take part in the similarity and move.
//
// Integration: with the associations held for one step, the dynamics of S_ke are linear,
//   dS/dt = -(F_k / s^2) (S - mean_ke),  F_k = sum_i f(k|i),  mean_ke = sum_i f(k|i) O_ie / F_k,
// so each step moves S_ke exactly along that solution over `flow_per_step` units of flow
// time. This is unconditionally stable however small the fuzziness gets, which a plain
// Euler step is not once s^2 reaches sigma_b^2 = 9e-4.
//
// Re-seeding (an addition to the thesis, off unless asked for): the equations never move a
// field away from objects it shares with another field, and two identical fields stay identical
// for ever. With re-seeding on, every `every` steps the fields are grouped into models (closer
// than `duplicate_tolerance`, as models are counted) and each model is given as many fields as
// the objects it holds (its mass, sum_i f(k|i) over its fields, rounded; at least one):
//   - a model's fields beyond its heaviest separate onto the objects it holds that no field
//     represents yet (farther than the tolerance, and than `reach` fuzziness units), so two
//     fields on two identical objects stay;
//   - fields beyond the number a model wants, and fields that hold nothing, go to the models
//     short of fields, onto the object such a model explains worst; failing that, onto the object
//     explained worst if it lies more than `threshold` fuzziness units
//     (sqrt(sum_e (S_ke - O_ie)^2 / s_ke^2) over the active features) from every field.
// A model holds an object when their association summed over the model's fields exceeds 1/2,
// so while the fuzziness is large nothing is held and nothing moves.
#ifndef NMFT_MODELLING_FIELDS_HPP
#define NMFT_MODELLING_FIELDS_HPP

#include <Eigen/Dense>
#include <random>
#include <vector>

namespace nmft {

struct FuzzinessSchedule {
  double alpha = 5e-4;
  double sigma_a = 1.0;
  double sigma_b = 0.03;
  // s^2 after `steps` steps with the feature.
  double variance(long steps) const;
};

struct Reseeding {
  bool enabled = false;
  long every = 100;        // steps between checks
  double threshold = 1.5;  // out of reach: nearest field this many s_ke away (last resort)
  double duplicate_tolerance = 0.05;  // fields closer than this (RMS) hold one model
  double reach = 1.0;                 // a field separates onto an object only beyond this many s_ke
  double idle_weight = 1e-3;          // a field with sum_i f(k|i) below this holds nothing
};

class ModellingFields {
 public:
  // objects: one row per object, one column per feature, values in [0, 1]. The fields start
  // uniform in [0, 1) in every feature, added or not.
  ModellingFields(Eigen::MatrixXd objects, int fields, std::mt19937_64& rng,
                  FuzzinessSchedule schedule = {}, double flow_per_step = 1e-3);

  // Feature e takes part from the current step on; its fuzziness schedule starts now.
  void add_feature(int feature);
  void add_features(int first, int count);
  void step();
  void run(long steps);
  void set_reseeding(const Reseeding& reseeding) { reseeding_ = reseeding; }
  // Checks once for surplus fields and models short of fields now; returns the moves made.
  int reseed();
  // Per field, the model it belongs to (a representative field's index): single-linkage groups
  // of fields closer than the duplicate tolerance, RMS over the active features.
  std::vector<int> models() const;
  long reseeds() const { return reseeds_; }

  // Places field k (every feature) by hand, e.g. to start from known fields.
  void set_field(int k, const Eigen::VectorXd& values) { fields_.row(k) = values.transpose(); }
  long steps() const { return steps_; }
  const Eigen::MatrixXd& fields() const { return fields_; }
  const Eigen::MatrixXd& objects() const { return objects_; }
  const std::vector<int>& active_features() const { return active_; }
  bool is_active(int feature) const;
  // f(k|i) on the active features: one row per field, one column per object.
  Eigen::MatrixXd associations() const;
  // The thesis's plotted value sqrt(sum_e S_ke^2 / d) over the active features.
  Eigen::VectorXd field_lengths() const;
  Eigen::VectorXd object_lengths() const;
  // s_ke^2 of each active feature now.
  Eigen::VectorXd active_variances() const;

 private:
  Eigen::MatrixXd active_columns(const Eigen::MatrixXd& m) const;

  Eigen::MatrixXd objects_;
  Eigen::MatrixXd fields_;
  FuzzinessSchedule schedule_;
  double flow_per_step_;
  std::vector<int> active_;
  std::vector<long> added_at_;  // per feature; -1 while absent
  long steps_ = 0;
  Reseeding reseeding_;
  long reseeds_ = 0;
};

// The vector length the thesis plots, over the given columns of each row.
Eigen::VectorXd row_lengths(const Eigen::MatrixXd& values, const std::vector<int>& columns);

}  // namespace nmft

#endif  // NMFT_MODELLING_FIELDS_HPP
