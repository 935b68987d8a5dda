#include "reaching/babble_sample.hpp"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "reaching/arm.hpp"

namespace reaching {

namespace {
constexpr int kColumns = 6 + kArmJoints;

std::string header() {
  std::string h = "x,y,z,true_x,true_y,true_z";
  for (const std::string& label : joint_labels()) h += "," + label;
  return h;
}
}  // namespace

void write_samples_csv(const std::string& path, const std::vector<BabbleSample>& samples) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write the babbling samples");
  out.precision(9);
  out << header() << "\n";
  for (const BabbleSample& s : samples) {
    out << s.measured.x() << "," << s.measured.y() << "," << s.measured.z() << ","
        << s.ground_truth.x() << "," << s.ground_truth.y() << "," << s.ground_truth.z();
    for (Eigen::Index j = 0; j < s.joints.size(); ++j) out << "," << s.joints[j];
    out << "\n";
  }
  if (!out) throw std::runtime_error(path + ": writing the babbling samples failed");
}

std::vector<BabbleSample> read_samples_csv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot read babbling samples (no such file?)");
  std::string line;
  if (!std::getline(in, line) || line != header())
    throw std::runtime_error(path + ":1: not a babbling-sample file: the header must be '" +
                             header() + "'");
  std::vector<BabbleSample> samples;
  for (int number = 2; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::vector<double> values;
    std::stringstream fields(line);
    for (std::string field; std::getline(fields, field, ',');) {
      size_t used = 0;
      double v = 0;
      try {
        v = std::stod(field, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used == 0 || used != field.size() || !std::isfinite(v))
        throw std::runtime_error(path + ":" + std::to_string(number) + ": '" + field +
                                 "' is not a number");
      values.push_back(v);
    }
    if (values.size() != kColumns)
      throw std::runtime_error(path + ":" + std::to_string(number) + ": " +
                               std::to_string(values.size()) + " values, expected " +
                               std::to_string(kColumns));
    BabbleSample s;
    s.measured = Eigen::Vector3d(values[0], values[1], values[2]);
    s.ground_truth = Eigen::Vector3d(values[3], values[4], values[5]);
    s.joints = Eigen::Map<Eigen::VectorXd>(values.data() + 6, kArmJoints);
    samples.push_back(std::move(s));
  }
  return samples;
}

}  // namespace reaching
