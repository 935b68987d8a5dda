#include "speech/template_projection.hpp"

#include <Eigen/Eigenvalues>
#include <stdexcept>
#include <string>

namespace cubsim::speech {
namespace {

struct Scatter {
  Eigen::MatrixXd within, between;
};

// Class (w, t) holds step t of every utterance of word w.
Scatter class_scatter(const std::vector<std::vector<nn::Sequence>>& by_word) {
  const Eigen::Index steps = by_word.at(0).at(0).rows(), columns = by_word[0][0].cols();
  std::vector<Eigen::MatrixXd> class_means;
  std::vector<double> class_sizes;
  Eigen::VectorXd grand = Eigen::VectorXd::Zero(columns);
  double samples = 0;
  Scatter s{Eigen::MatrixXd::Zero(columns, columns), Eigen::MatrixXd::Zero(columns, columns)};
  for (const auto& utterances : by_word) {
    Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(steps, columns);
    for (const nn::Sequence& u : utterances) mean += u;
    mean /= static_cast<double>(utterances.size());
    for (const nn::Sequence& u : utterances) {
      const Eigen::MatrixXd centred = u - mean;
      s.within.noalias() += centred.transpose() * centred;
    }
    grand += mean.colwise().sum().transpose() * static_cast<double>(utterances.size());
    samples += static_cast<double>(utterances.size() * static_cast<size_t>(steps));
    class_means.push_back(std::move(mean));
    class_sizes.push_back(static_cast<double>(utterances.size()));
  }
  grand /= samples;
  for (size_t w = 0; w < class_means.size(); ++w) {
    const Eigen::MatrixXd centred = class_means[w].rowwise() - grand.transpose();
    s.between.noalias() += class_sizes[w] * centred.transpose() * centred;
  }
  s.within /= samples;
  s.between /= samples;
  return s;
}

void check_shapes(const std::vector<std::vector<nn::Sequence>>& by_word) {
  if (by_word.size() < 2) throw std::invalid_argument("a template projection needs two words");
  for (const auto& utterances : by_word) {
    if (utterances.empty())
      throw std::invalid_argument("a template projection needs utterances of every word");
    for (const nn::Sequence& u : utterances)
      if (u.rows() != by_word[0][0].rows() || u.cols() != by_word[0][0].cols() || u.size() == 0)
        throw std::invalid_argument(
            "a template projection needs template inputs of one shape (steps x features)");
  }
}

}  // namespace

TemplateProjection TemplateProjection::fit(const std::vector<std::vector<nn::Sequence>>& by_word,
                                           int dimensions, double regularisation) {
  check_shapes(by_word);
  const Eigen::Index columns = by_word[0][0].cols();
  if (dimensions < 1 || dimensions > columns)
    throw std::invalid_argument("a template projection keeps 1 to " + std::to_string(columns) +
                                " dimensions, not " + std::to_string(dimensions));
  if (!(regularisation >= 0 && regularisation <= 1))
    throw std::invalid_argument("a template projection's regularisation must be in [0, 1], not " +
                                std::to_string(regularisation));
  Scatter s = class_scatter(by_word);
  const double mean_variance = s.within.trace() / static_cast<double>(columns);
  if (!(mean_variance > 0))
    throw std::invalid_argument("a template projection needs utterances that differ");
  s.within.diagonal().array() += regularisation * mean_variance + 1e-12 * mean_variance;
  // between v = lambda within v, with v' within v = 1: unit spread within the classes.
  const Eigen::GeneralizedSelfAdjointEigenSolver<Eigen::MatrixXd> solver(s.between, s.within);
  if (solver.info() != Eigen::Success)
    throw std::invalid_argument("the template projection's discriminant analysis failed");
  TemplateProjection projection;
  // Eigenvalues ascend: the most discriminant directions are the last.
  projection.map_ = solver.eigenvectors().rightCols(dimensions).rowwise().reverse();
  projection.map_ = projection.map_.cast<float>().cast<double>();
  return projection;
}

nn::Sequence TemplateProjection::apply(const nn::Sequence& input) const {
  if (empty()) return input;
  if (input.cols() != map_.rows())
    throw std::invalid_argument("the template projection maps " + std::to_string(map_.rows()) +
                                " features, not " + std::to_string(input.cols()));
  return input * map_;
}

void TemplateProjection::save(StateWriter& out) const {
  out.put(static_cast<int32_t>(map_.rows()));
  out.put(static_cast<int32_t>(map_.cols()));
  const Eigen::MatrixXf stored = map_.cast<float>();
  out.put(std::vector<float>(stored.data(), stored.data() + stored.size()));
}

TemplateProjection TemplateProjection::load(StateReader& in) {
  const auto rows = in.get<int32_t>(), cols = in.get<int32_t>();
  const std::vector<float> stored = in.get_vector<float>();
  TemplateProjection projection;
  if (rows == 0 && cols == 0 && stored.empty()) return projection;
  if (rows < 1 || rows > 10000 || cols < 1 || cols > rows ||
      stored.size() != static_cast<size_t>(rows) * static_cast<size_t>(cols))
    throw std::runtime_error("an implausible template projection in a speech model");
  projection.map_ = Eigen::Map<const Eigen::MatrixXf>(stored.data(), rows, cols).cast<double>();
  if (!projection.map_.allFinite())
    throw std::runtime_error("a template projection with values that are not numbers");
  return projection;
}

}  // namespace cubsim::speech
