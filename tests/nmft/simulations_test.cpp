#include "nmft/simulations.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "nmft/field_plot.hpp"

using namespace nmft;

namespace {
SimulationResult run(int number, uint64_t seed, bool reseed = false) {
  std::mt19937_64 rng(seed);
  const SimulationSpec spec = make_simulation(number, rng);
  RunOptions options;
  options.flow_per_step = default_flow_per_step(number);
  options.reseeding.enabled = reseed;
  return run_simulation(spec, rng, options);
}
}  // namespace

TEST(Simulations, UnknownNumberIsRefusedWithTheValidOnes) {
  std::mt19937_64 rng(1);
  try {
    make_simulation(7, rng);
    FAIL() << "simulation 7 accepted";
  } catch (const std::out_of_range& e) {
    EXPECT_NE(std::string(e.what()).find("1, 2, 3, 4, 5 or 6"), std::string::npos);
  }
}

TEST(Simulations, ModelsAreCountedByDistinctFields) {
  Eigen::MatrixXd fields(4, 2);
  fields << 0.1, 0.1, 0.11, 0.1, 0.5, 0.5, 0.9, 0.1;
  EXPECT_EQ(count_models(fields, {0, 1}, 0.05), 3);
  EXPECT_EQ(count_models(fields, {1}, 0.05), 2);
}

// Thesis Figures 12 and 13 with the thesis's dynamics alone: after 25,000 steps red alone gives
// 4 models (the two 0.5 objects share one) and red + green 5 in 18 of these 20 seeds (the
// misses put three fields on the two 0.5 objects and one between 0.2 and 0.3). When green joins
// at step 12,500, though, they have 4 models in only 7 of them: see the test below.
TEST(Simulations, OneFindsFourThenFiveModelsInMostSeedsWithTheThesisDynamics) {
  int four = 0, five = 0;
  for (uint64_t seed = 1; seed <= 20; ++seed) {
    const SimulationResult r = run(1, seed);
    four += r.metrics.at("baseline_models_found") == 4;
    five += r.metrics.at("models_found") == 5 && r.metrics.at("matched_fraction") == 1.0;
    EXPECT_EQ(r.metrics.at("reseeds"), 0);
  }
  EXPECT_GE(four, 17);
  EXPECT_GE(five, 17);
}

// The goal as the thesis shows it: 4 models when green joins at step 12,500 (Figure 13's
// "4 fields initially found"), 4 at the end of the red-only run (Figure 12) and 5 after green.
// The fuzziness at step 12,500 (0.053) is only just below the spacing of 0.1, 0.2, 0.3, so
// without re-seeding the fields have separated them in 7 of seeds 1-20 and 8 of 21-40.
TEST(Simulations, OneFindsFourThenFiveModelsInNineteenOfTwentySeedsWithReseeding) {
  for (uint64_t first : {1, 21}) {
    int good = 0;
    for (uint64_t seed = first; seed < first + 20; ++seed) {
      const SimulationResult r = run(1, seed, true);
      good += r.metrics.at("models_before_green") == 4 &&
              r.metrics.at("baseline_models_found") == 4 && r.metrics.at("models_found") == 5 &&
              r.metrics.at("matched_fraction") == 1.0;
    }
    EXPECT_GE(good, 19) << "seeds " << first << "-" << first + 19;
  }
}

// Simulation 4: 112 actions, 112 fields. The thesis reports 96 % matched; the issue asks for
// 99 %. The plain dynamics leave surplus fields stranded (about 0.7 matched).
TEST(Simulations, FourMatchesNinetyNinePercentOfTheActionsWithReseeding) {
  const SimulationResult r = run(4, 1, true);
  EXPECT_GE(r.metrics.at("matched_fraction"), 0.99);
  EXPECT_EQ(r.metrics.at("models_found"), 112);
  EXPECT_GT(r.metrics.at("reseeds"), 0);
}

// Simulation 5: the word joins at half-time; every action is then named by its own word.
TEST(Simulations, FiveNamesEveryActionWithReseeding) {
  const SimulationResult r = run(5, 1, true);
  EXPECT_EQ(r.metrics.at("named_fraction"), 1.0);
  EXPECT_GE(r.metrics.at("matched_fraction"), 0.99);
}

TEST(Simulations, TwoFindsTheFiveTeacherPostures) {
  const SimulationResult r = run(2, 1);
  EXPECT_EQ(r.metrics.at("models_found"), 5);
  EXPECT_EQ(r.metrics.at("matched_fraction"), 1.0);
  EXPECT_LT(r.metrics.at("max_prototype_error"), 0.01);
}

TEST(Simulations, ThreeRecoversTenModelsFromNoisyObjects) {
  const SimulationResult r = run(3, 1);
  EXPECT_EQ(r.metrics.at("objects"), 1000);
  EXPECT_EQ(r.metrics.at("models_found"), 10);
  EXPECT_GT(r.metrics.at("matched_fraction"), 0.8);
}

TEST(Simulations, PlotIsWrittenAsPng) {
  std::mt19937_64 rng(2);
  const SimulationSpec spec = make_simulation(1, rng);
  const SimulationResult r = run_simulation(spec, rng, {});
  const auto file = std::filesystem::temp_directory_path() / "cubsim_nmft_plot_test.png";
  write_field_plot(file, spec, r);
  std::ifstream in(file, std::ios::binary);
  char magic[4] = {};
  in.read(magic, 4);
  EXPECT_EQ(std::string(magic + 1, 3), "PNG");
  EXPECT_GT(std::filesystem::file_size(file), 5000u);
  std::filesystem::remove(file);
  EXPECT_THROW(write_field_plot("/no/such/folder/plot.png", spec, r), std::runtime_error);
}
