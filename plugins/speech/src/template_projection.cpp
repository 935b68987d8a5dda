#include "speech/template_projection.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <stdexcept>
#include <string>

namespace cubsim::speech {
namespace {

struct Scatter {
  Eigen::MatrixXd within, between;
};

// The scatter within and between the classes of labelled rows (labels 0 to classes - 1; a
// label no row has is no class).
Scatter labelled_scatter(const Eigen::MatrixXd& rows, const std::vector<int>& labels, int classes) {
  const Eigen::Index columns = rows.cols();
  Eigen::MatrixXd means = Eigen::MatrixXd::Zero(classes, columns);
  Eigen::VectorXd sizes = Eigen::VectorXd::Zero(classes);
  for (Eigen::Index i = 0; i < rows.rows(); ++i) {
    means.row(labels[static_cast<size_t>(i)]) += rows.row(i);
    sizes(labels[static_cast<size_t>(i)]) += 1;
  }
  for (int c = 0; c < classes; ++c)
    if (sizes(c) > 0) means.row(c) /= sizes(c);
  Eigen::MatrixXd centred = rows;
  for (Eigen::Index i = 0; i < rows.rows(); ++i)
    centred.row(i) -= means.row(labels[static_cast<size_t>(i)]);
  const double samples = static_cast<double>(rows.rows());
  const Eigen::RowVectorXd grand = rows.colwise().mean();
  const Eigen::MatrixXd apart = (means.rowwise() - grand).array().colwise() * sizes.array().sqrt();
  return {centred.transpose() * centred / samples, apart.transpose() * apart / samples};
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

void check_labels(const Eigen::MatrixXd& rows, const std::vector<int>& labels, int classes) {
  if (static_cast<size_t>(rows.rows()) != labels.size() || rows.rows() == 0 || rows.cols() == 0)
    throw std::invalid_argument("a template projection needs one class label per feature row");
  std::vector<bool> seen(static_cast<size_t>(std::max(classes, 0)), false);
  for (const int label : labels) {
    if (label < 0 || label >= classes)
      throw std::invalid_argument("a template projection's class labels must be 0 to " +
                                  std::to_string(classes - 1) + ", not " + std::to_string(label));
    seen[static_cast<size_t>(label)] = true;
  }
  if (std::count(seen.begin(), seen.end(), true) < 2)
    throw std::invalid_argument("a template projection needs rows of two classes or more");
}

}  // namespace

TemplateProjection TemplateProjection::fit(const std::vector<std::vector<nn::Sequence>>& by_word,
                                           int dimensions, double regularisation) {
  check_shapes(by_word);
  const Eigen::Index steps = by_word[0][0].rows(), columns = by_word[0][0].cols();
  Eigen::Index count = 0;
  for (const auto& utterances : by_word) count += static_cast<Eigen::Index>(utterances.size());
  Eigen::MatrixXd rows(count * steps, columns);
  std::vector<int> labels;
  labels.reserve(static_cast<size_t>(count * steps));
  Eigen::Index next = 0;
  for (size_t w = 0; w < by_word.size(); ++w)
    for (const nn::Sequence& u : by_word[w]) {
      rows.middleRows(next, steps) = u;
      next += steps;
      // Class (w, t) holds step t of every utterance of word w.
      for (Eigen::Index t = 0; t < steps; ++t)
        labels.push_back(static_cast<int>(static_cast<Eigen::Index>(w) * steps + t));
    }
  return fit_labelled(rows, labels, static_cast<int>(by_word.size() * static_cast<size_t>(steps)),
                      dimensions, regularisation);
}

TemplateProjection TemplateProjection::fit_labelled(const Eigen::MatrixXd& rows,
                                                    const std::vector<int>& labels, int classes,
                                                    int dimensions, double regularisation) {
  check_labels(rows, labels, classes);
  const Eigen::Index columns = rows.cols();
  if (dimensions < 1 || dimensions > columns)
    throw std::invalid_argument("a template projection keeps 1 to " + std::to_string(columns) +
                                " dimensions, not " + std::to_string(dimensions));
  if (!(regularisation >= 0 && regularisation <= 1))
    throw std::invalid_argument("a template projection's regularisation must be in [0, 1], not " +
                                std::to_string(regularisation));
  Scatter s = labelled_scatter(rows, labels, classes);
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
