// --record DIR: after each tick, every image port with a new message is saved as a PNG frame in
// a folder named after the port (/icub/cam/left -> DIR/icub_cam_left/000001.png, numbered from 1
// per port), and with video also appended to an MP4 per port (DIR/icub_cam_left.mp4).
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <opencv2/videoio.hpp>
#include <string>

#include "port_bus.hpp"

namespace cubsim::host {

class ImageRecorder {
 public:
  // Creates dir; throws std::runtime_error when it cannot.
  ImageRecorder(std::filesystem::path dir, bool video, double frames_per_second = 30.0);
  ImageRecorder(const ImageRecorder&) = delete;
  ImageRecorder& operator=(const ImageRecorder&) = delete;
  ~ImageRecorder();

  // Saves the new images of the bus; throws std::runtime_error when a file cannot be written.
  void record(const PortBus& bus);
  // Closes the videos; safe to call twice.
  void finish();

  // The folder name of a port: the name without its leading '/', other '/' as '_'.
  static std::string folder_name(const std::string& port);

 private:
  struct Track {
    uint64_t last_sequence = 0;
    uint64_t frames = 0;
    std::filesystem::path folder;
    cv::VideoWriter video;
    cv::Size video_size;
  };

  void save(Track& track, const std::string& port, const cubsim_image& image);

  std::filesystem::path dir_;
  bool video_;
  double frames_per_second_;
  std::map<std::string, Track> tracks_;
};

}  // namespace cubsim::host
