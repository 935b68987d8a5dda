// Model files and sample files: saved and loaded intact, broken ones refused with a reason.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cubsim/nn/model_file.hpp>
#include <filesystem>
#include <fstream>
#include <functional>

#include "error_of.hpp"
#include "reaching/arm.hpp"
#include "reaching/babble_sample.hpp"
#include "reaching/reaching_model.hpp"

namespace {

using namespace reaching;
namespace fs = std::filesystem;

fs::path scratch(const std::string& name) {
  const fs::path dir =
      fs::temp_directory_path() / ("reaching_files_test_" + std::to_string(getpid()));
  fs::create_directories(dir);
  return dir / name;
}

ReachingModel small_model() {
  cubsim::nn::Rng rng(2);
  cubsim::nn::Mlp net({3, 10, 5}, cubsim::nn::Activation::Sigmoid, cubsim::nn::Activation::Sigmoid,
                      rng);
  Range workspace{Eigen::Vector3d(0.1, -0.3, -0.1), Eigen::Vector3d(0.35, 0.0, 0.25)};
  Range joints{Eigen::VectorXd::Constant(5, -90), Eigen::VectorXd::Constant(5, 90)};
  const Arm arm = make_arm("right");
  return ReachingModel(net, workspace, joints, {arm.motors.begin(), arm.motors.end()});
}

TEST(ReachingFiles, ModelRoundTripGivesTheSameJoints) {
  const ReachingModel model = small_model();
  const fs::path path = scratch("right.model");
  cubsim::nn::save_model(path, model);
  const auto loaded = cubsim::nn::load_model<ReachingModel>(path);
  const Eigen::Vector3d p(0.25, -0.15, 0.0);
  EXPECT_EQ(model.joints_for(p), loaded.joints_for(p));
  EXPECT_EQ(loaded.motors()[0], "r_shoulder_pitch");
}

TEST(ReachingFiles, BrokenModelFilesAreRefusedNamingTheFile) {
  const fs::path path = scratch("broken.model");
  cubsim::nn::save_model(path, small_model());
  const auto size = fs::file_size(path);
  fs::resize_file(path, size - 9);
  EXPECT_NE(error_of([&] { cubsim::nn::load_model<ReachingModel>(path); }).find(path.string()),
            std::string::npos);
  std::ofstream(path) << "not a model";
  EXPECT_THROW(cubsim::nn::load_model<ReachingModel>(path), cubsim::nn::ModelFileError);
  // A network of another kind (a bare MLP) is not a reaching model.
  cubsim::nn::Rng rng(1);
  cubsim::nn::save_model(path, cubsim::nn::Mlp({3, 4, 5}, cubsim::nn::Activation::Sigmoid,
                                               cubsim::nn::Activation::Sigmoid, rng));
  EXPECT_NE(
      error_of([&] { cubsim::nn::load_model<ReachingModel>(path); }).find("reaching.arm_model"),
      std::string::npos);
}

TEST(ReachingFiles, SamplesRoundTripAndMalformedLinesAreNamed) {
  const fs::path path = scratch("samples.csv");
  Eigen::VectorXd q(5);
  q << -30, 20, 30, 60, 45;
  write_samples_csv(path, {{{0.2, -0.1, 0.05}, {0.21, -0.1, 0.05}, q}});
  const auto back = read_samples_csv(path);
  ASSERT_EQ(back.size(), 1u);
  EXPECT_NEAR(back[0].ground_truth.x(), 0.21, 1e-9);
  EXPECT_NEAR(back[0].joints[4], 45, 1e-9);
  {
    std::ofstream out(path, std::ios::app);
    out << "0.1,0.2,oops,0,0,0,1,2,3,4,5\n";
  }
  EXPECT_NE(error_of([&] { read_samples_csv(path); }).find(":3: 'oops' is not a number"),
            std::string::npos);
  std::ofstream(path) << "a,b,c\n";
  EXPECT_NE(error_of([&] { read_samples_csv(path); }).find("not a babbling-sample file"),
            std::string::npos);
}

TEST(ReachingFiles, OnlyRightAndLeftAreArms) {
  EXPECT_EQ(make_arm("left").motors[3], "l_elbow");
  EXPECT_NE(error_of([] { make_arm("middle"); }).find("use right or left"), std::string::npos);
}

}  // namespace
