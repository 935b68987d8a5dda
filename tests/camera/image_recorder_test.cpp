// The --record image recorder: one PNG per new image per port, named after the port, and an
// MP4 per port with video.
#include "image_recorder.hpp"

#include <gtest/gtest.h>

#include <cubsim/messages.hpp>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/videoio.hpp>

#include "port_bus.hpp"

namespace {

using cubsim::host::ImageRecorder;
using cubsim::host::PortBus;

cubsim::Image gradient(uint8_t red) {
  cubsim::Image image;
  image.width = 8;
  image.height = 4;
  image.pixels.resize(8 * 4 * 3);
  for (size_t i = 0; i < image.pixels.size(); i += 3) {
    image.pixels[i] = red;
    image.pixels[i + 1] = static_cast<uint8_t>(i);
    image.pixels[i + 2] = 200;
  }
  return image;
}

void publish(PortBus& bus, int32_t port, const cubsim::Image& image, double stamp) {
  const auto view = image.view();
  bus.publish(port, &view.c, stamp);
}

std::filesystem::path fresh_dir(const std::string& name) {
  const auto dir = std::filesystem::path(SCRATCH_DIR) / name;
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(ImageRecorder, SavesEachNewImageOncePerPortAsNumberedPngs) {
  PortBus bus;
  const int32_t left = bus.open("/icub/cam/left", CUBSIM_MSG_IMAGE, CUBSIM_PORT_OUT, "camera");
  bus.open("/icub/cam/right", CUBSIM_MSG_IMAGE, CUBSIM_PORT_OUT, "camera");  // never published
  bus.open("/numbers", CUBSIM_MSG_VECTOR, CUBSIM_PORT_OUT, "other");
  const auto dir = fresh_dir("recorder_png");
  ImageRecorder recorder(dir, false);
  publish(bus, left, gradient(10), 0.1);
  recorder.record(bus);
  recorder.record(bus);  // nothing new
  publish(bus, left, gradient(90), 0.2);
  recorder.record(bus);
  recorder.finish();

  const auto folder = dir / "icub_cam_left";
  ASSERT_TRUE(std::filesystem::exists(folder / "000001.png"));
  ASSERT_TRUE(std::filesystem::exists(folder / "000002.png"));
  EXPECT_FALSE(std::filesystem::exists(folder / "000003.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "icub_cam_right"));
  EXPECT_FALSE(std::filesystem::exists(dir / "numbers"));

  const cv::Mat second = cv::imread((folder / "000002.png").string(), cv::IMREAD_COLOR);
  ASSERT_EQ(second.cols, 8);
  ASSERT_EQ(second.rows, 4);
  const cv::Vec3b pixel = second.at<cv::Vec3b>(1, 2);  // BGR
  const size_t index = (1 * 8 + 2) * 3;
  EXPECT_EQ(pixel[2], 90);
  EXPECT_EQ(pixel[1], static_cast<uint8_t>(index));
  EXPECT_EQ(pixel[0], 200);
}

TEST(ImageRecorder, WritesAnMp4PerPortWithVideo) {
  PortBus bus;
  const int32_t wide = bus.open("/icub/cam/wide", CUBSIM_MSG_IMAGE, CUBSIM_PORT_OUT, "camera");
  const auto dir = fresh_dir("recorder_video");
  {
    ImageRecorder recorder(dir, true);
    for (int frame = 0; frame < 5; ++frame) {
      cubsim::Image image = gradient(static_cast<uint8_t>(40 * frame));
      image.width = 32, image.height = 16;
      image.pixels.assign(32 * 16 * 3, static_cast<uint8_t>(40 * frame));
      publish(bus, wide, image, frame * 0.1);
      recorder.record(bus);
    }
    recorder.finish();
  }
  const auto movie = dir / "icub_cam_wide.mp4";
  ASSERT_TRUE(std::filesystem::exists(movie));
  cv::VideoCapture capture(movie.string());
  ASSERT_TRUE(capture.isOpened());
  EXPECT_EQ(static_cast<int>(capture.get(cv::CAP_PROP_FRAME_COUNT)), 5);
  EXPECT_TRUE(std::filesystem::exists(dir / "icub_cam_wide" / "000005.png"));
}

TEST(ImageRecorder, FolderNamesFollowThePortName) {
  EXPECT_EQ(ImageRecorder::folder_name("/icub/cam/left"), "icub_cam_left");
  EXPECT_EQ(ImageRecorder::folder_name("/wide"), "wide");
}

}  // namespace
