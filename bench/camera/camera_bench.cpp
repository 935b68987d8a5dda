// Stereo frame rate of camera_osmesa inside cubsim against a bare OSMesa program drawing the
// same scene (bare_osmesa.cpp), measured in the same run: rounds interleaved (bare, plugin,
// bare, plugin, ...), the median of each side reported, so that a loaded machine slows both alike.
//   bench_camera [--frames N] [--rounds R] [--json FILE]
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "bare_osmesa.hpp"
#include "scene.hpp"
#include "world_spec.hpp"

namespace {

const std::filesystem::path kWorld =
    std::filesystem::path(CUBSIM_SOURCE_DIR) / "bench/camera/icub_cameras.world.xml";

double bare_stereo_ms(camera_bench::BareOsmesa& bare, int frames) {
  bare.render_stereo();  // warm-up
  const auto begin = std::chrono::steady_clock::now();
  for (int i = 0; i < frames; ++i) bare.render_stereo();
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - begin)
             .count() /
         frames;
}

// The plugin times its own step (pose queries, both renders, both publishes).
double plugin_stereo_ms(int frames) {
  const auto report = std::filesystem::temp_directory_path() / "bench_camera_report.json";
  const std::string command = std::string(CUBSIM_EXE) + " --quiet run " + kWorld.string() +
                              " --steps " + std::to_string(frames) + " --report " +
                              report.string() + " 2>&1";
  FILE* pipe = popen(command.c_str(), "r");
  std::array<char, 4096> buffer;
  std::string output;
  size_t n = 0;
  while (pipe && (n = fread(buffer.data(), 1, buffer.size(), pipe)) > 0)
    output.append(buffer.data(), n);
  if (pipe == nullptr || pclose(pipe) != 0)
    throw std::runtime_error("cubsim run failed:\n" + output);
  std::ifstream in(report);
  return nlohmann::json::parse(in)["metrics"]["camera"]["mean_render_ms"].get<double>();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const size_t n = v.size();
  return n % 2 == 1 ? v[n / 2] : (v[n / 2 - 1] + v[n / 2]) / 2;
}

}  // namespace

int main(int argc, char** argv) {
  int frames = 300, rounds = 5;
  std::string json_file;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--frames")
      frames = std::atoi(argv[i + 1]);
    else if (flag == "--rounds")
      rounds = std::max(1, std::atoi(argv[i + 1]));
    else if (flag == "--json")
      json_file = argv[i + 1];
    else
      return std::cerr << "usage: bench_camera [--frames N] [--rounds R] [--json FILE]\n", 2;
  }
  setenv("LP_NUM_THREADS", "0", 0);
  try {
    const cubsim::host::WorldSpec world = cubsim::host::load_world(kWorld);
    const cubsim::host::Scene scene(world);
    camera_bench::BareOsmesa bare(scene.c());
    std::vector<double> bare_ms, plugin_ms;
    for (int round = 0; round < rounds; ++round) {
      bare_ms.push_back(bare_stereo_ms(bare, frames));
      plugin_ms.push_back(plugin_stereo_ms(frames));
    }
    const double bare_fps = 1000 / median(bare_ms), plugin_fps = 1000 / median(plugin_ms);
    const double ratio = plugin_fps / bare_fps;
    std::printf("stereo 320x240, %d frames, median of %d interleaved rounds\n", frames, rounds);
    std::printf("  bare OSMesa  : %7.3f ms  %7.1f fps  (best %.3f ms)\n", median(bare_ms), bare_fps,
                *std::min_element(bare_ms.begin(), bare_ms.end()));
    std::printf("  camera_osmesa: %7.3f ms  %7.1f fps  (best %.3f ms)\n", median(plugin_ms),
                plugin_fps, *std::min_element(plugin_ms.begin(), plugin_ms.end()));
    std::printf("  ratio plugin/bare: %.3f (goal >= 0.8)\n", ratio);
    if (!json_file.empty()) {
      std::ofstream(json_file) << nlohmann::json{{"frames", frames},
                                                 {"rounds", rounds},
                                                 {"bare_stereo_ms", bare_ms},
                                                 {"plugin_stereo_ms", plugin_ms},
                                                 {"bare_stereo_fps", bare_fps},
                                                 {"plugin_stereo_fps", plugin_fps},
                                                 {"ratio", ratio},
                                                 {"goal", 0.8}}
                                      .dump(2)
                               << "\n";
    }
    return 0;
  } catch (const std::exception& e) {
    std::cerr << "bench_camera: " << e.what() << "\n";
    return 1;
  }
}
