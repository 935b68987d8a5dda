#include "cubsim/nn/model_file.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>

#include "cubsim/nn/jordan.hpp"
#include "cubsim/nn/mlp.hpp"
#include "cubsim/nn/rnnpb.hpp"
#include "cubsim/nn/som.hpp"

using namespace cubsim::nn;
namespace fs = std::filesystem;

namespace {

class ModelFile : public ::testing::Test {
 protected:
  void SetUp() override {
    folder_ = fs::temp_directory_path() /
              ("cubsim_nnkit_" +
               std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(folder_);
    fs::create_directories(folder_);
  }
  void TearDown() override { fs::remove_all(folder_); }

  std::vector<char> read(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
  }
  void write(const fs::path& p, const std::vector<char>& bytes) {
    std::ofstream(p, std::ios::binary)
        .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  }
  Mlp trained_mlp() {
    Rng rng(5);
    Mlp net({3, 10, 5}, Activation::Sigmoid, Activation::Tanh, rng);
    for (int i = 0; i < 20; ++i)
      net.train(Eigen::Vector3d(0.1 * i, 0.2, -0.3), Eigen::VectorXd::Zero(5), 0.1, 0.9);
    return net;
  }
  // The refusal message of loading `p` as an MLP.
  std::string refusal(const fs::path& p) {
    try {
      load_model<Mlp>(p);
    } catch (const ModelFileError& e) {
      return e.what();
    }
    return "";
  }

  fs::path folder_;
};

}  // namespace

TEST_F(ModelFile, MlpRoundTripGivesIdenticalOutputsAndTraining) {
  Mlp net = trained_mlp();
  save_model(folder_ / "reach.model", net);
  Mlp loaded = load_model<Mlp>(folder_ / "reach.model");
  const Eigen::Vector3d x(0.4, -0.1, 0.7);
  EXPECT_EQ(net.forward(x), loaded.forward(x));
  // Momentum is part of the model: the next training steps agree too.
  net.train(x, Eigen::VectorXd::Ones(5), 0.1, 0.9);
  loaded.train(x, Eigen::VectorXd::Ones(5), 0.1, 0.9);
  EXPECT_EQ(net.forward(x), loaded.forward(x));
  for (const auto& entry : fs::directory_iterator(folder_))
    EXPECT_EQ(entry.path().filename(), "reach.model") << "temporary file left behind";
}

TEST_F(ModelFile, JordanRnnpbAndSomRoundTrip) {
  Rng rng(6);
  JordanNetwork jordan(6, 5, 9, 0.5, Activation::Sigmoid, Activation::Sigmoid, rng);
  jordan.step(Eigen::VectorXd::Constant(6, 0.3));
  save_model(folder_ / "grasp.model", jordan);
  JordanNetwork jordan_loaded = load_model<JordanNetwork>(folder_ / "grasp.model");
  EXPECT_EQ(jordan.step(Eigen::VectorXd::Constant(6, 0.1)),
            jordan_loaded.step(Eigen::VectorXd::Constant(6, 0.1)));

  Rnnpb rnnpb({.features = 2, .context = 3, .parametric_biases = 2, .hidden = 6}, rng);
  Sequence s = Eigen::MatrixXd::Constant(5, 2, 0.5);
  s(2, 0) = 0.9;
  rnnpb.train_epoch({s, s.reverse()}, {});
  save_model(folder_ / "speech.model", rnnpb);
  const Rnnpb rnnpb_loaded = load_model<Rnnpb>(folder_ / "speech.model");
  EXPECT_EQ(rnnpb.training_pb(1), rnnpb_loaded.training_pb(1));
  EXPECT_EQ(rnnpb.generate(Eigen::Vector2d(0.2, 0.3), rnnpb.training_pb(0), 6),
            rnnpb_loaded.generate(Eigen::Vector2d(0.2, 0.3), rnnpb_loaded.training_pb(0), 6));

  SelfOrganisingMap som(10, 10, 4, {}, rng);
  som.train(Eigen::Vector4d(0.1, 0.2, 0.3, 0.4));
  save_model(folder_ / "som.model", som);
  SelfOrganisingMap som_loaded = load_model<SelfOrganisingMap>(folder_ / "som.model");
  EXPECT_EQ(som.weights(), som_loaded.weights());
  EXPECT_EQ(som.train(Eigen::Vector4d(0.9, 0.2, 0.3, 0.4)),
            som_loaded.train(Eigen::Vector4d(0.9, 0.2, 0.3, 0.4)));
  EXPECT_EQ(som.weights(), som_loaded.weights());
}

TEST_F(ModelFile, SavingReplacesAnExistingFile) {
  save_model(folder_ / "m.model", trained_mlp());
  Rng rng(99);
  const Mlp other({3, 2, 5}, Activation::Tanh, Activation::Linear, rng);
  save_model(folder_ / "m.model", other);
  EXPECT_EQ(load_model<Mlp>(folder_ / "m.model").layer_sizes(), other.layer_sizes());
}

TEST_F(ModelFile, TruncatedFileIsRefusedByName) {
  const fs::path p = folder_ / "cut.model";
  save_model(p, trained_mlp());
  std::vector<char> bytes = read(p);
  bytes.resize(bytes.size() - 9);
  write(p, bytes);
  const std::string message = refusal(p);
  EXPECT_NE(message.find(p.string()), std::string::npos) << message;
  EXPECT_NE(message.find("truncated"), std::string::npos) << message;
  bytes.resize(10);
  write(p, bytes);
  EXPECT_NE(refusal(p).find("not a cubsim model file"), std::string::npos);
}

TEST_F(ModelFile, CorruptedByteIsRefusedByChecksum) {
  const fs::path p = folder_ / "flip.model";
  save_model(p, trained_mlp());
  std::vector<char> bytes = read(p);
  bytes[bytes.size() / 2] ^= 0x10;
  write(p, bytes);
  const std::string message = refusal(p);
  EXPECT_NE(message.find(p.string()), std::string::npos) << message;
  EXPECT_NE(message.find("corrupted"), std::string::npos) << message;
}

TEST_F(ModelFile, AnotherFormatVersionIsRefusedWithBothVersions) {
  const fs::path p = folder_ / "future.model";
  save_model(p, trained_mlp());
  std::vector<char> bytes = read(p);
  const uint32_t future = kModelFileVersion + 1;
  std::memcpy(bytes.data() + 8, &future, sizeof(future));
  write(p, bytes);
  const std::string message = refusal(p);
  EXPECT_NE(message.find("version " + std::to_string(future)), std::string::npos) << message;
  EXPECT_NE(message.find("reads version " + std::to_string(kModelFileVersion)), std::string::npos)
      << message;
}

TEST_F(ModelFile, AnotherKindOfModelIsRefused) {
  Rng rng(1);
  save_model(folder_ / "som.model", SelfOrganisingMap(2, 2, 3, {}, rng));
  const std::string message = refusal(folder_ / "som.model");
  EXPECT_NE(message.find("nn.som"), std::string::npos) << message;
  EXPECT_NE(message.find("nn.mlp"), std::string::npos) << message;
}

TEST_F(ModelFile, MissingFileIsReportedNotCrashed) {
  EXPECT_NE(refusal(folder_ / "absent.model").find("cannot open"), std::string::npos);
  EXPECT_THROW(save_model(folder_ / "no_such_folder" / "m.model", trained_mlp()), ModelFileError);
}
