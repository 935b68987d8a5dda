#include "batch_runner.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <spdlog/spdlog.h>
#include <sys/wait.h>
#include <unistd.h>

#include <boost/dll/runtime_symbol_info.hpp>
#include <charconv>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <stdexcept>
#include <thread>

#include "batch_progress.hpp"
#include "batch_results.hpp"

extern char** environ;

namespace cubsim::host {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

uint64_t parse_count(std::string_view text, const std::string& what) {
  uint64_t value = 0;
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  if (error != std::errc() || end != text.data() + text.size())
    throw std::invalid_argument(what + " '" + std::string(text) + "' is not a whole number");
  return value;
}

}  // namespace

Shard parse_shard(const std::string& text) {
  const size_t slash = text.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument("--shard takes I/K (the I-th of K slices, from 0), not '" + text +
                                "'");
  Shard shard{parse_count(std::string_view(text).substr(0, slash), "shard index"),
              parse_count(std::string_view(text).substr(slash + 1), "shard count")};
  if (shard.count == 0 || shard.index >= shard.count)
    throw std::invalid_argument("--shard " + text + ": the index must be below the count");
  return shard;
}

std::optional<Shard> shard_from_slurm() {
  const char* id = std::getenv("SLURM_ARRAY_TASK_ID");
  if (id == nullptr) return std::nullopt;
  const char* count = std::getenv("SLURM_ARRAY_TASK_COUNT");
  const char* min = std::getenv("SLURM_ARRAY_TASK_MIN");
  if (count == nullptr)
    throw std::invalid_argument("SLURM_ARRAY_TASK_ID is set but SLURM_ARRAY_TASK_COUNT is not");
  const uint64_t first = min ? parse_count(min, "SLURM_ARRAY_TASK_MIN") : 0;
  const uint64_t task = parse_count(id, "SLURM_ARRAY_TASK_ID");
  if (task < first)
    throw std::invalid_argument("SLURM_ARRAY_TASK_ID is below SLURM_ARRAY_TASK_MIN");
  return parse_shard(std::to_string(task - first) + "/" + count);
}

std::vector<uint64_t> episodes_to_run(const BatchOptions& options,
                                      const std::vector<nlohmann::json>& finished) {
  const auto done = finished_episodes(finished);
  std::vector<uint64_t> episodes;
  for (uint64_t k = options.shard.index; k < options.episodes; k += options.shard.count)
    if (!done.count(k)) episodes.push_back(k);
  return episodes;
}

namespace {

struct RunningEpisode {
  uint64_t episode = 0;
  uint64_t seed = 0;
  pid_t pid = -1;
  Clock::time_point started;
  bool timed_out = false;
  fs::path folder;
};

std::vector<std::string> episode_arguments(const BatchOptions& options, const RunningEpisode& e) {
  std::vector<std::string> args{boost::dll::program_location().string(),
                                "-q",
                                "run",
                                options.world.string(),
                                "--seed",
                                std::to_string(e.seed),
                                "--report",
                                (e.folder / "report.json").string(),
                                "--output",
                                (e.folder / "output").string()};
  for (const auto& assignment : options.overrides) args.insert(args.end(), {"--set", assignment});
  for (const auto& folder : options.plugin_path)
    args.insert(args.end(), {"--plugin-path", folder.string()});
  if (options.steps) args.insert(args.end(), {"--steps", std::to_string(*options.steps)});
  if (options.duration) args.insert(args.end(), {"--duration", std::to_string(*options.duration)});
  return args;
}

// Starts one episode with standard input from /dev/null and its output in the episode's log.
pid_t spawn_episode(const std::vector<std::string>& args, const fs::path& log) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(),
                                   O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int error = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0)
    throw std::runtime_error(std::string("cannot start an episode: ") + std::strerror(error));
  return pid;
}

std::string tail_of(const fs::path& file, size_t bytes) {
  std::ifstream in(file, std::ios::binary);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  return text.size() > bytes ? text.substr(text.size() - bytes) : text;
}

nlohmann::json episode_result(const RunningEpisode& e, int wait_status, double wall_seconds) {
  nlohmann::json result = {{"episode", e.episode}, {"seed", e.seed}, {"wall_time_s", wall_seconds}};
  const fs::path report_file = e.folder / "report.json";
  nlohmann::json report;
  if (std::ifstream in(report_file); in) report = nlohmann::json::parse(in, nullptr, false);
  if (WIFEXITED(wait_status)) {
    result["exit_code"] = WEXITSTATUS(wait_status);
  } else if (WIFSIGNALED(wait_status)) {
    const char* name = sigabbrev_np(WTERMSIG(wait_status));
    result["signal"] = name ? std::string("SIG") + name : std::to_string(WTERMSIG(wait_status));
  }
  const bool ok = WIFEXITED(wait_status) && WEXITSTATUS(wait_status) == 0 && report.is_object();
  result["status"] = e.timed_out ? "timeout" : ok ? "ok" : "failed";
  if (report.is_object()) {
    result["sim_time_s"] = report.value("sim_time_s", 0.0);
    result["metrics"] = report.value("metrics", nlohmann::json::object());
    if (report.contains("error")) result["error"] = report["error"];
  }
  if (!ok && !result.contains("error")) result["error"] = tail_of(e.folder / "log.txt", 600);
  return result;
}

std::string failure_line(const nlohmann::json& result) {
  std::string line = "episode " + result["episode"].dump() + " (seed " + result["seed"].dump() +
                     ") " + result["status"].get<std::string>();
  if (result.contains("signal")) line += ", killed by " + result["signal"].get<std::string>();
  if (result.contains("exit_code")) line += ", exit code " + result["exit_code"].dump();
  return line;
}

class EpisodePool {
 public:
  EpisodePool(const BatchOptions& options, const fs::path& workspace)
      : options_(options), workspace_(workspace) {}

  void start(uint64_t episode) {
    RunningEpisode e{episode, options_.base_seed + episode,
                     -1,      Clock::now(),
                     false,   workspace_ / ("episode-" + std::to_string(episode))};
    fs::create_directories(e.folder);
    e.pid = spawn_episode(episode_arguments(options_, e), e.folder / "log.txt");
    running_.push_back(std::move(e));
  }

  // Reaps finished episodes and kills those over the time limit; returns the finished ones.
  std::vector<nlohmann::json> collect() {
    std::vector<nlohmann::json> finished;
    for (auto it = running_.begin(); it != running_.end();) {
      const double seconds = std::chrono::duration<double>(Clock::now() - it->started).count();
      if (!it->timed_out && seconds > options_.time_limit_s) {
        ::kill(it->pid, SIGKILL);
        it->timed_out = true;
      }
      int status = 0;
      if (::waitpid(it->pid, &status, WNOHANG) != it->pid) {
        ++it;
        continue;
      }
      finished.push_back(episode_result(*it, status, seconds));
      if (!options_.keep_episode_files && finished.back()["status"] == "ok")
        fs::remove_all(it->folder);
      it = running_.erase(it);
    }
    return finished;
  }

  size_t running() const { return running_.size(); }

 private:
  const BatchOptions& options_;
  fs::path workspace_;
  std::vector<RunningEpisode> running_;
};

}  // namespace

std::vector<nlohmann::json> run_batch(const BatchOptions& options,
                                      const std::vector<uint64_t>& episodes) {
  // Episode folders sit beside the results, so that failed episodes' logs can be read later.
  const fs::path workspace = fs::path(options.out.string() + ".episodes");
  ResultsAppender results(options.out);
  EpisodePool pool(options, workspace);
  BatchProgress progress(episodes.size());
  std::vector<nlohmann::json> outcomes;
  size_t next = 0, failed = 0;
  while (next < episodes.size() || pool.running() > 0) {
    while (next < episodes.size() && pool.running() < options.jobs) pool.start(episodes[next++]);
    for (nlohmann::json& result : pool.collect()) {
      results.append(result);
      if (result["status"] != "ok") {
        ++failed;
        progress.note(failure_line(result));
      }
      outcomes.push_back(std::move(result));
    }
    progress.update(outcomes.size(), failed, pool.running());
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  progress.finish();
  std::error_code ignored;
  if (fs::is_empty(workspace, ignored)) fs::remove(workspace, ignored);
  return outcomes;
}

}  // namespace cubsim::host
