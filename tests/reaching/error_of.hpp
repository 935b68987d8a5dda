// The message a call throws, or "" when it returns: what the broken-input tests compare.
#ifndef REACHING_TESTS_ERROR_OF_HPP
#define REACHING_TESTS_ERROR_OF_HPP

#include <exception>
#include <functional>
#include <string>

inline std::string error_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const std::exception& e) {
    return e.what();
  }
  return "";
}

#endif
