// A shared library without the cubsim entry point: a swap to it must be refused.
extern "C" int not_a_cubsim_plugin() {
  return 42;
}
