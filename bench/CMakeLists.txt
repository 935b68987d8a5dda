# Benchmarks: each folder or file here is one measurement, reported as ratios against a baseline
# measured in the same run.
file(GLOB CUBSIM_BENCH_DIRS LIST_DIRECTORIES true ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir IN LISTS CUBSIM_BENCH_DIRS)
  if(IS_DIRECTORY ${dir} AND EXISTS ${dir}/CMakeLists.txt)
    add_subdirectory(${dir})
  endif()
endforeach()
