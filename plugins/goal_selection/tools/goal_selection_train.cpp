// goal_selection_train: builds the goal selection training set (the speech model's learned PB of
// each of the 28 commands, joined with recorded vision features of the named object), trains
// the 9-15-4 network with the thesis's settings (Table 22), saves the model atomically and
// writes the RMSE curve (CSV and PNG); prints the figures as JSON. PBs the speech model inferred
// for spoken commands (goal_selection_pbs) can join the set (--heard-pbs, the training voices')
// or only be checked (--check-pbs, held-out voices').
//
//   goal_selection_train --speech-model models/commands.speech-model
//     --objects out/vision_objects.csv --heard-pbs heard_training.csv
//     --check-pbs heard_held_out.csv --model models/goal_selection.model --plot rmse.png
#include <unistd.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <cubsim/nn/model_file.hpp>
#include <fstream>

#include "enactive/goal_training_data.hpp"
#include "enactive/heard_pbs.hpp"
#include "enactive/rmse_plot.hpp"
#include "speech/speech_model.hpp"

namespace {

using namespace cubsim::enactive;

std::map<std::string, Eigen::Vector2d> learned_pbs(const std::filesystem::path& path) {
  const auto model = cubsim::nn::load_model<cubsim::speech::SpeechModel>(path);
  std::map<std::string, Eigen::Vector2d> pbs;
  for (size_t i = 0; i < model.labels().size(); ++i) {
    const Eigen::VectorXd& pb = model.word_pbs()[i];
    if (pb.size() != kPbCount)
      throw std::runtime_error(path.string() + ": PB vectors have " + std::to_string(pb.size()) +
                               " values, the goal selection network takes 2");
    pbs[model.labels()[i]] = pb;
  }
  return pbs;
}

// One sample per command: the mean of its object's views (the accuracy "on the 28 commands").
std::vector<GoalSample> one_per_command(const std::vector<GoalSample>& samples) {
  std::vector<GoalSample> out;
  for (const Command& c : all_commands()) {
    GoalSample mean{c.text, Eigen::VectorXd::Zero(kFeatureCount + kPbCount), c.goal};
    int n = 0;
    for (const GoalSample& s : samples)
      if (s.label == c.text) mean.input += s.input, ++n;
    mean.input /= std::max(n, 1);
    out.push_back(mean);
  }
  return out;
}

void print_check(const char* name, const HeardPbCheck& check) {
  std::printf(",\n  \"%s_pbs\": %d,\n  \"%s_pbs_wrong\": %d,\n  \"%s_accuracy\": %.6g", name,
              check.pbs, name, check.pbs_wrong, name, check.accuracy);
  for (const std::string& w : check.wrong)
    std::fprintf(stderr, "%s: wrong goal for %s\n", name, w.c_str());
}

std::vector<HeardPb> read_all_heard_pbs(const std::vector<std::filesystem::path>& files) {
  std::vector<HeardPb> rows;
  for (const auto& f : files) {
    auto more = read_heard_pbs(f);
    rows.insert(rows.end(), more.begin(), more.end());
  }
  return rows;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Trains the goal selection network (thesis Table 22)");
  std::filesystem::path speech_model, model, plot, curve;
  std::vector<std::filesystem::path> objects, heard_pbs, check_pbs;
  int heard_views = 1;
  std::vector<std::string> colours{"red", "yellow", "green", "blue", "magenta"};
  GoalTraining settings;
  std::vector<int> strides{10};
  uint64_t seed = 1;
  app.add_option("--speech-model", speech_model, "speech model of the commands vocabulary")
      ->required();
  app.add_option("--objects", objects,
                 "port_recorder CSVs of /vision/objects (the fixed scene, random layouts, ...)")
      ->required();
  app.add_option("--model", model, "where to save the trained network")->required();
  app.add_option("--plot", plot, "RMSE curve (PNG)");
  app.add_option("--curve", curve, "RMSE curve (CSV)");
  app.add_option("--colours", colours, "the vision plugin's colour classes, in order")
      ->delimiter(',');
  app.add_option("--iterations", settings.iterations, "on-line training steps (50000)");
  app.add_option("--learning-rate", settings.learning_rate, "learning rate (0.07)");
  app.add_option("--momentum", settings.momentum, "momentum (0)");
  app.add_option("--stride", strides,
                 "take every n-th recorded frame of an object: one for every CSV, or one per CSV");
  app.add_option("--heard-pbs", heard_pbs,
                 "goal_selection_pbs CSVs whose PBs heard right join the training set");
  app.add_option("--heard-views", heard_views, "views of the named object per heard PB (1)")
      ->check(CLI::Range(1, 1000));
  app.add_option("--check-pbs", check_pbs,
                 "goal_selection_pbs CSVs whose PBs heard right are checked with every view");
  app.add_option("--seed", seed, "random seed");
  CLI11_PARSE(app, argc, argv);
  try {
    if (strides.size() != 1 && strides.size() != objects.size())
      throw std::runtime_error("give one --stride for every --objects file, or one per file (" +
                               std::to_string(objects.size()) + " files, " +
                               std::to_string(strides.size()) + " strides)");
    auto views = object_views(read_recorded_objects(objects[0]), colours, strides[0]);
    for (size_t i = 1; i < objects.size(); ++i) {
      const auto more = object_views(read_recorded_objects(objects[i]), colours,
                                     strides[strides.size() == 1 ? 0 : i]);
      for (const auto& [name, seen] : more) {
        auto& all = views[name];
        all.insert(all.end(), seen.begin(), seen.end());
      }
    }
    auto samples = goal_samples(learned_pbs(speech_model), views);
    const auto learned_count = samples.size();
    const auto heard = read_all_heard_pbs(heard_pbs);
    const auto heard_samples = heard_pb_samples(heard, views, heard_views);
    samples.insert(samples.end(), heard_samples.begin(), heard_samples.end());
    cubsim::nn::Rng rng(seed);
    GoalNetwork network(rng);
    const bool terminal = isatty(STDERR_FILENO);
    const auto result = network.train(samples, settings, rng, [&](int it) {
      if (terminal)
        std::fprintf(stderr, "\rgoal selection: iteration %d/%d", it, settings.iterations);
    });
    if (terminal) std::fprintf(stderr, "\n");
    cubsim::nn::save_model(model, network.mlp());
    if (!curve.empty()) {
      std::ofstream out(curve);
      out << "iteration,rmse\n";
      for (const auto& [it, rmse] : result.rmse_curve) out << it << ',' << rmse << '\n';
    }
    if (!plot.empty()) write_rmse_plot(plot, result.rmse_curve, "goal selection: RMSE");
    const std::vector<GoalSample> learned(samples.begin(),
                                          samples.begin() + static_cast<long>(learned_count));
    std::printf("{\n  \"samples\": %zu,\n  \"heard_pb_samples\": %zu,\n", samples.size(),
                heard_samples.size());
    std::printf("  \"iterations\": %d,\n  \"learning_rate\": %g,\n", settings.iterations,
                settings.learning_rate);
    std::printf("  \"rmse\": %.6g,\n  \"accuracy_samples\": %.6g,\n", result.rmse, result.accuracy);
    std::printf("  \"accuracy_learned_pbs\": %.6g,\n", network.accuracy(learned));
    std::printf("  \"accuracy_28_commands\": %.6g", network.accuracy(one_per_command(learned)));
    if (!heard.empty()) print_check("heard", check_heard_pbs(network, heard, views));
    if (!check_pbs.empty())
      print_check("check", check_heard_pbs(network, read_all_heard_pbs(check_pbs), views));
    std::printf("\n}\n");
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "goal_selection_train: %s\n", e.what());
    return 1;
  }
}
