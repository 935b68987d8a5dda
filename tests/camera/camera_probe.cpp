// camera_probe: an experiment plugin that, at sim time `at`, finds the blob of one colour
// (`channel`: 0 red, 1 green, 2 blue dominating the other two) in the left and right eye images
// and reports its centroid with what the image says about its camera (intrinsics, world pose,
// stamp), the world position of the `target` body and a digest of the pixels; then it ends the
// run. The tests in this folder check those figures against the pinhole model.
#include <cubsim/plugin.hpp>
#include <sstream>

namespace {

struct Blob {
  double u = -1, v = -1;
  long long pixels = 0;
};

Blob find_blob(const cubsim::Image& image, int channel) {
  Blob blob;
  double su = 0, sv = 0;
  for (uint32_t y = 0; y < image.height; ++y) {
    for (uint32_t x = 0; x < image.width; ++x) {
      const uint8_t* p = &image.pixels[(static_cast<size_t>(y) * image.width + x) * 3];
      const int value = p[channel];
      const int other = std::max(p[(channel + 1) % 3], p[(channel + 2) % 3]);
      if (value < 50 || value < 2 * other) continue;
      su += x, sv += y, ++blob.pixels;
    }
  }
  if (blob.pixels > 0) blob.u = su / blob.pixels, blob.v = sv / blob.pixels;
  return blob;
}

// FNV-1a: equal images give equal digests, and a one-pixel change changes it.
std::string digest(const std::vector<uint8_t>& bytes) {
  uint64_t h = 1469598103934665603ull;
  for (uint8_t b : bytes) h = (h ^ b) * 1099511628211ull;
  std::ostringstream out;
  out << std::hex << h;
  return out.str();
}

std::string eye_json(const cubsim::Received<cubsim::Image>& received, const Blob& blob) {
  const cubsim::Image& m = received.payload;
  std::ostringstream out;
  out.precision(12);
  out << "{\"u\":" << blob.u << ",\"v\":" << blob.v << ",\"pixels\":" << blob.pixels
      << ",\"width\":" << m.width << ",\"height\":" << m.height << ",\"fx\":" << m.fx
      << ",\"fy\":" << m.fy << ",\"cx\":" << m.cx << ",\"cy\":" << m.cy
      << ",\"stamp\":" << received.stamp << ",\"digest\":\"" << digest(m.pixels) << "\",\"pose\":[";
  for (int i = 0; i < CUBSIM_POSE_SIZE; ++i) out << (i ? "," : "") << m.pose[i];
  out << "]}";
  return out.str();
}

class CameraProbe : public cubsim::Plugin {
 public:
  using Plugin::Plugin;

  void configure() override {
    at_ = param<double>("at", 0.5);
    channel_ = param<int>("channel", 0);
    if (channel_ < 0 || channel_ > 2)
      throw std::runtime_error("camera_probe: channel is 0, 1 or 2");
    target_ = host().find_body(required_param<std::string>("target"));
    if (target_ < 0) throw std::runtime_error("camera_probe: no such target body");
    left_ = input<cubsim::Image>("/icub/cam/left");
    right_ = input<cubsim::Image>("/icub/cam/right");
  }

  void step(double t, double) override {
    if (done_ || t < at_) return;
    const auto left = left_.latest();
    const auto right = right_.latest();
    if (!left || !right) return;
    done_ = true;
    host().report_json("left", eye_json(*left, find_blob(left->payload, channel_)));
    host().report_json("right", eye_json(*right, find_blob(right->payload, channel_)));
    const cubsim::Pose p = host().body_pose(target_);
    std::ostringstream target;
    target.precision(12);
    target << "[" << p[0] << "," << p[1] << "," << p[2] << "]";
    host().report_json("target", target.str());
    host().request_stop(false, "camera_probe: measured");
  }

 private:
  double at_ = 0;
  int channel_ = 0;
  int32_t target_ = -1;
  bool done_ = false;
  cubsim::Input<cubsim::Image> left_, right_;
};

}  // namespace

CUBSIM_PLUGIN(CameraProbe, "camera_probe", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "Finds a coloured blob in both eye images and reports it with the camera data")
