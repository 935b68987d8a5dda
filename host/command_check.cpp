#include "commands.hpp"

#include <iostream>

namespace cubsim::host {

namespace {

// Every plugin the world names that cannot be found or loaded, one message each.
std::vector<std::string> missing_plugins(const WorldSpec& world,
                                         const std::vector<std::filesystem::path>& plugin_path) {
  std::vector<std::filesystem::path> folders{world.file.parent_path()};
  folders.insert(folders.end(), plugin_path.begin(), plugin_path.end());
  const PluginFinder finder(folders);
  std::vector<std::string> problems;
  std::vector<const PluginSpec*> specs{&world.physics};
  for (const auto& spec : world.plugins) specs.push_back(&spec);
  for (const PluginSpec* spec : specs) {
    try {
      if (spec->library.empty())
        finder.find(spec->plugin);
      else
        PluginFinder::load_file(spec->library);
    } catch (const std::exception& e) {
      problems.push_back(spec->where.str() + ": " + e.what());
    }
  }
  return problems;
}

}  // namespace

int check_world(const CheckCommand& command) {
  std::vector<std::string> problems;
  try {
    WorldSpec world = load_world(command.world);
    RunOptions options;
    options.overrides = command.overrides;
    options.plugin_path = command.plugin_path;
    options.check_only = true;
    apply_run_options(world, options);
    problems = missing_plugins(world, command.plugin_path);
    if (problems.empty()) {
      options.overrides.clear();  // already applied
      Simulation simulation(world, options);
      std::cout << command.world.string() << ": ok (" << world.robots.size() << " robots, "
                << world.objects.size() << " objects, " << world.plugins.size() + 1
                << " plugins, " << simulation.context().scene->c().body_count << " bodies)\n";
      return 0;
    }
  } catch (const std::exception& e) {
    problems.push_back(e.what());
  }
  for (const auto& problem : problems) std::cerr << problem << '\n';
  std::cerr << command.world.string() << ": " << problems.size()
            << (problems.size() == 1 ? " problem\n" : " problems\n");
  return 1;
}

}  // namespace cubsim::host
