// Plugins that declare an ABI this host must refuse. They are built from the C header alone,
// with their ABI numbers set from the compile line.
#include <cubsim/cubsim.h>

namespace {
void* create(const cubsim_host_services*) { return nullptr; }
int32_t ok(void*) { return CUBSIM_OK; }
int32_t step(void*, double, double) { return CUBSIM_OK; }
int32_t save(void*, void*, cubsim_write_fn) { return CUBSIM_OK; }
int32_t load(void*, const uint8_t*, uint64_t) { return CUBSIM_OK; }
void destroy(void*) {}
const char* last_error(void*) { return "never created"; }
}  // namespace

extern "C" CUBSIM_EXPORT const cubsim_plugin_descriptor* CUBSIM_ENTRY_POINT(void) {
  static cubsim_plugin_descriptor d = {sizeof(cubsim_plugin_descriptor),
                                       DECLARED_ABI_MAJOR,
                                       DECLARED_ABI_MINOR,
                                       PLUGIN_NAME,
                                       "9.9.9",
                                       CUBSIM_KIND_COGNITIVE,
                                       "declares a future ABI",
                                       &create,
                                       &ok,
                                       &ok,
                                       &step,
                                       &save,
                                       &load,
                                       &ok,
                                       &destroy,
                                       &last_error,
                                       nullptr};
  return &d;
}
