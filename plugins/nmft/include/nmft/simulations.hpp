// The thesis's six NMFT simulations (section 4.5–4.6): their data, when each feature joins,
// how many fields, and the figures that judge the outcome.
#ifndef NMFT_SIMULATIONS_HPP
#define NMFT_SIMULATIONS_HPP

#include <Eigen/Dense>
#include <map>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "nmft/lexicon.hpp"
#include "nmft/modelling_fields.hpp"

namespace nmft {

// Features [first, first + count) join the similarity at `step`.
struct FeatureStage {
  long step = 0;
  int first = 0;
  int count = 0;
  std::string label;
};

struct SimulationSpec {
  int number = 0;
  std::string title;
  Eigen::MatrixXd objects;     // one row per object (or action)
  std::vector<int> category;   // per object: the category (posture, action, prototype) it shows
  Eigen::MatrixXd prototypes;  // per category: its true feature values
  int fields = 0;
  long steps = 0;
  std::vector<FeatureStage> stages;
  // When not empty: a companion run from the same initial fields with only these stages
  // (simulation 1's R-only run, the thesis's Figure 12); its figures get a "baseline_" prefix.
  std::vector<FeatureStage> baseline_stages;
  std::optional<Lexicon> lexicon;  // simulations with words: one word per category
  int word_feature = -1;
};

struct RunOptions {
  double flow_per_step = 1e-3;
  double merge_tolerance = 0.05;  // fields closer than this (RMS over features) are one model
  long record_every = 50;         // the thesis plots t/50
  // Off: the thesis's dynamics alone. run_simulation takes the duplicate tolerance from
  // merge_tolerance, so that "one model" means the same when counting and re-seeding.
  Reseeding reseeding;
};

struct SimulationResult {
  std::map<std::string, double> metrics;
  std::vector<Eigen::VectorXd> history;  // field lengths, one entry every record_every steps
  long record_every = 50;
  Eigen::VectorXd object_lengths;  // at the end, over every feature
  Eigen::MatrixXd fields;          // at the end
};

// The flow time per step each simulation uses unless told otherwise. The dynamics move a
// field at a rate proportional to the number of objects it holds, so simulations with many
// objects per field take shorter steps.
double default_flow_per_step(int number);
// Simulation `number` (1–6); the random stream draws simulation 3's noisy objects and the
// simulations' lexicons. Throws std::out_of_range for another number.
SimulationSpec make_simulation(int number, std::mt19937_64& rng);
// The random stream initialises the fields.
SimulationResult run_simulation(const SimulationSpec& spec, std::mt19937_64& rng,
                                const RunOptions& options = {});

// Evaluation, over the given feature columns.
int count_models(const Eigen::MatrixXd& fields, const std::vector<int>& columns, double tolerance);
// Share of objects whose nearest field has the object's own category as its nearest prototype.
double matched_fraction(const SimulationSpec& spec, const Eigen::MatrixXd& fields,
                        const std::vector<int>& columns);
// Largest distance from a prototype to its nearest field.
double max_prototype_error(const SimulationSpec& spec, const Eigen::MatrixXd& fields,
                           const std::vector<int>& columns);
// Share of categories the learner names right: the field nearest to the category's posture
// (word left out) carries a word feature whose nearest lexicon word is the category's own.
double named_fraction(const SimulationSpec& spec, const Eigen::MatrixXd& fields);
// Row index of the field nearest to `point` over the columns.
int nearest_row(const Eigen::MatrixXd& rows, const Eigen::VectorXd& point,
                const std::vector<int>& columns);

}  // namespace nmft

#endif  // NMFT_SIMULATIONS_HPP
