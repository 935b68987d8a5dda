// The nmft plugin: runs one of the thesis's six NMFT simulations when the run starts, writes
// the field-evolution plot into the run's output folder and reports the figures under
// metrics.<instance> (models_found, objects, matched_fraction, and each simulation's own).
//
// The whole simulation runs inside start(): it is a batch computation on fixed data that
// takes about a second, and finishing before the first tick makes the report complete
// whatever --duration the run is given. With stop_when_done (the default) the plugin then
// asks the host to end the run.
#include <cmath>
#include <cubsim/plugin.hpp>
#include <random>
#include <sstream>

#include "nmft/field_plot.hpp"
#include "nmft/simulations.hpp"

namespace {

class NmftPlugin : public cubsim::Plugin {
 public:
  using cubsim::Plugin::Plugin;

  void configure() override {
    simulation_ = param<int>("simulation", 1);
    if (simulation_ < 1 || simulation_ > 6)
      throw std::runtime_error("parameter 'simulation' = " + std::to_string(simulation_) +
                               " names no NMFT simulation: use 1, 2, 3, 4, 5 or 6");
    options_.flow_per_step =
        param<double>("flow_per_step", nmft::default_flow_per_step(simulation_));
    options_.merge_tolerance = param<double>("merge_tolerance", options_.merge_tolerance);
    // Re-seeding assumes every object is a noiseless exemplar of its own category, as when
    // there is one field per object (simulations 1, 2, 4–6); simulation 3's noisy objects would
    // pull surplus fields onto outliers.
    options_.reseeding.enabled = param<bool>("reseed", simulation_ != 3);
    options_.reseeding.threshold = param<double>("reseed_threshold", options_.reseeding.threshold);
    options_.reseeding.every =
        static_cast<long>(param<long long>("reseed_every", options_.reseeding.every));
    if (!(options_.reseeding.threshold > 0) || options_.reseeding.every < 1)
      throw std::runtime_error("parameters 'reseed_threshold' and 'reseed_every' must be positive");
    if (!(options_.flow_per_step > 0) || !(options_.merge_tolerance > 0))
      throw std::runtime_error("parameters 'flow_per_step' and 'merge_tolerance' must be positive");
    plot_name_ =
        param<std::string>("plot", "nmft_simulation_" + std::to_string(simulation_) + ".png");
    stop_when_done_ = param<bool>("stop_when_done", true);
    seed_ = host().random_u64();
  }

  void start() override {
    std::mt19937_64 rng(seed_);
    const nmft::SimulationSpec spec = nmft::make_simulation(simulation_, rng);
    host().info(spec.title + ": " + std::to_string(spec.objects.rows()) + " objects, " +
                std::to_string(spec.fields) + " fields, " + std::to_string(spec.steps) + " steps");
    const nmft::SimulationResult result = nmft::run_simulation(spec, rng, options_);
    const std::string plot = host().output_dir() + "/" + plot_name_;
    nmft::write_field_plot(plot, spec, result);
    report(spec, result, plot);
    done_ = true;
    if (stop_when_done_)
      host().request_stop(false, "NMFT simulation " + std::to_string(simulation_) + " finished");
  }

  std::vector<uint8_t> save_state() override {
    cubsim::StateWriter out("nmft", 1);
    out.put(static_cast<int32_t>(simulation_));
    out.put(static_cast<uint8_t>(done_));
    return out.bytes();
  }

  void load_state(const std::vector<uint8_t>& bytes) override {
    cubsim::StateReader in(bytes, "nmft", 1, 1);
    simulation_ = in.get<int32_t>();
    done_ = in.get<uint8_t>() != 0;
  }

 private:
  void report(const nmft::SimulationSpec& spec, const nmft::SimulationResult& result,
              const std::string& plot) {
    host().report("simulation", simulation_);
    host().report_json("title", quoted(spec.title));
    host().report_json("plot", quoted(plot));
    host().report("flow_per_step", options_.flow_per_step);
    std::ostringstream summary;
    for (const auto& [key, value] : result.metrics) {
      host().report(key, value);
      summary << " " << key << "=" << value;
    }
    host().info("NMFT simulation " + std::to_string(simulation_) + ":" + summary.str());
  }

  static std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
      if (c == '"' || c == '\\') out += '\\';
      out += c;
    }
    return out + "\"";
  }

  int simulation_ = 1;
  nmft::RunOptions options_;
  std::string plot_name_;
  bool stop_when_done_ = true;
  uint64_t seed_ = 0;
  bool done_ = false;
};

}  // namespace

CUBSIM_PLUGIN(NmftPlugin, "nmft", "1.0.0", CUBSIM_KIND_EXPERIMENT,
              "Neural modelling fields: the thesis's six concept-formation simulations")
