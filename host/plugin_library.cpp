#include "plugin_library.hpp"

#include <boost/dll/library_info.hpp>

#include <exception>

namespace cubsim::host {

std::string host_abi() {
  return std::to_string(CUBSIM_ABI_MAJOR) + "." + std::to_string(CUBSIM_ABI_MINOR);
}

std::string PluginLibrary::abi() const {
  return std::to_string(descriptor->abi_major) + "." + std::to_string(descriptor->abi_minor);
}

const char* kind_name(int32_t kind) {
  switch (kind) {
    case CUBSIM_KIND_PHYSICS: return "physics";
    case CUBSIM_KIND_SENSOR: return "sensor";
    case CUBSIM_KIND_COGNITIVE: return "cognitive";
    case CUBSIM_KIND_EXPERIMENT: return "experiment";
    default: return "unknown";
  }
}

namespace {

// The sentence a user reads when a library is refused; nullopt when the descriptor is fine.
std::optional<std::string> check_descriptor(const std::filesystem::path& file,
                                            const cubsim_plugin_descriptor* d) {
  const std::string where = file.string();
  if (d == nullptr) return where + ": its entry point returned no descriptor";
  // Read the version fields first: they sit at the same offsets in every ABI version.
  const std::string theirs = std::to_string(d->abi_major) + "." + std::to_string(d->abi_minor);
  if (d->abi_major != CUBSIM_ABI_MAJOR || d->abi_minor > CUBSIM_ABI_MINOR)
    return where + " is built for plugin ABI " + theirs + ", but this host speaks plugin ABI " +
           host_abi() + " (it loads " + std::to_string(CUBSIM_ABI_MAJOR) + ".0 to " + host_abi() +
           "); rebuild the plugin against this cubsim's SDK";
  if (d->size < sizeof(cubsim_plugin_descriptor))
    return where + ": its descriptor is " + std::to_string(d->size) + " bytes, smaller than ABI " +
           theirs + "'s " + std::to_string(sizeof(cubsim_plugin_descriptor)) +
           "; the library is damaged or was built with a mismatched header";
  if (d->name == nullptr || d->name[0] == '\0' || d->version == nullptr)
    return where + ": its descriptor has no name or no version";
  if (!d->create || !d->configure || !d->start || !d->step || !d->save_state ||
      !d->load_state || !d->stop || !d->destroy || !d->last_error)
    return where + ": its descriptor lacks a required callback";
  if (d->kind == CUBSIM_KIND_PHYSICS) {
    const cubsim_physics_api* p = d->physics;
    if (p == nullptr || p->size < sizeof(cubsim_physics_api) || !p->build || !p->body_pose ||
        !p->body_velocity || !p->joint_state || !p->set_body_pose)
      return where + ": it is a physics plugin without a complete physics-backend table";
  }
  if (std::string(kind_name(d->kind)) == "unknown")
    return where + ": its descriptor declares unknown plugin kind " + std::to_string(d->kind);
  return std::nullopt;
}

}  // namespace

LoadAttempt load_plugin_library(const std::filesystem::path& file,
                                const std::filesystem::path& load_as) {
  LoadAttempt attempt;
  const std::filesystem::path mapped = load_as.empty() ? file : load_as;
  try {
    // Refuse files without the entry point before mapping them: mapping runs their constructors.
    boost::dll::library_info info(mapped.string());
    bool exported = false;
    for (const std::string& symbol : info.symbols())
      if (symbol == CUBSIM_ENTRY_POINT_NAME) exported = true;
    if (!exported) {
      attempt.refusal = file.string() + " does not export the entry point " +
                        CUBSIM_ENTRY_POINT_NAME + "; it is not a cubsim plugin";
      return attempt;
    }
    auto library = std::make_shared<boost::dll::shared_library>(
        mapped.string(), boost::dll::load_mode::rtld_now | boost::dll::load_mode::rtld_local);
    auto entry = library->get<const cubsim_plugin_descriptor*()>(CUBSIM_ENTRY_POINT_NAME);
    const cubsim_plugin_descriptor* descriptor = entry();
    if (auto refusal = check_descriptor(file, descriptor)) {
      attempt.refusal = *refusal;
      return attempt;
    }
    attempt.library = PluginLibrary{file, std::move(library), descriptor};
  } catch (const std::exception& e) {
    attempt.refusal = file.string() + " cannot be loaded: " + e.what();
  }
  return attempt;
}

}  // namespace cubsim::host
