#include "image_recorder.hpp"

#include <cstdio>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

namespace cubsim::host {
namespace {

cv::Mat to_bgr(const cubsim_image& image) {
  const int type = image.channels == 1 ? CV_8UC1 : image.channels == 3 ? CV_8UC3 : CV_8UC4;
  // OpenCV only reads through this header: the const_cast never leads to a write.
  const cv::Mat view(static_cast<int>(image.height), static_cast<int>(image.width), type,
                     const_cast<uint8_t*>(image.pixels), image.stride);
  cv::Mat bgr;
  if (image.channels == 1) cv::cvtColor(view, bgr, cv::COLOR_GRAY2BGR);
  if (image.channels == 3) cv::cvtColor(view, bgr, cv::COLOR_RGB2BGR);
  if (image.channels == 4) cv::cvtColor(view, bgr, cv::COLOR_RGBA2BGR);
  return bgr;
}

std::string frame_name(uint64_t frame) {
  char name[32];
  std::snprintf(name, sizeof(name), "%06llu.png", static_cast<unsigned long long>(frame));
  return name;
}

}  // namespace

ImageRecorder::ImageRecorder(std::filesystem::path dir, bool video, double frames_per_second)
    : dir_(std::move(dir)), video_(video), frames_per_second_(frames_per_second) {
  std::error_code error;
  std::filesystem::create_directories(dir_, error);
  if (error)
    throw std::runtime_error("--record: cannot create '" + dir_.string() + "': " + error.message());
}

ImageRecorder::~ImageRecorder() {
  finish();
}

std::string ImageRecorder::folder_name(const std::string& port) {
  std::string name = port;
  while (!name.empty() && name.front() == '/') name.erase(name.begin());
  for (char& c : name)
    if (c == '/') c = '_';
  return name;
}

void ImageRecorder::record(const PortBus& bus) {
  for (const auto& port : bus.ports()) {
    if (port->type != CUBSIM_MSG_IMAGE || !port->has_message) continue;
    Track& track = tracks_[port->name];
    if (port->sequence == track.last_sequence) continue;
    track.last_sequence = port->sequence;
    save(track, port->name, *static_cast<const cubsim_image*>(port->latest.payload()));
  }
}

void ImageRecorder::save(Track& track, const std::string& port, const cubsim_image& image) {
  if (image.channels != 1 && image.channels != 3 && image.channels != 4)
    throw std::runtime_error("--record: port " + port + " has images of " +
                             std::to_string(image.channels) + " channels; PNG takes 1, 3 or 4");
  if (track.folder.empty()) {
    track.folder = dir_ / folder_name(port);
    std::filesystem::create_directories(track.folder);
  }
  const cv::Mat bgr = to_bgr(image);
  const std::filesystem::path file = track.folder / frame_name(++track.frames);
  if (!cv::imwrite(file.string(), bgr))
    throw std::runtime_error("--record: cannot write " + file.string());
  if (!video_) return;
  if (!track.video.isOpened()) {
    const std::filesystem::path movie = dir_ / (folder_name(port) + ".mp4");
    track.video.open(movie.string(), cv::VideoWriter::fourcc('m', 'p', '4', 'v'),
                     frames_per_second_, bgr.size());
    if (!track.video.isOpened())
      throw std::runtime_error("--record-video: cannot open " + movie.string() + " for writing");
    track.video_size = bgr.size();
  }
  if (bgr.size() != track.video_size)
    throw std::runtime_error("--record-video: port " + port + " changed its image size mid-run");
  track.video.write(bgr);
}

void ImageRecorder::finish() {
  for (auto& [name, track] : tracks_)
    if (track.video.isOpened()) track.video.release();
}

}  // namespace cubsim::host
