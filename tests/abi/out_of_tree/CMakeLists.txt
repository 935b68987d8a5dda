# A plugin project outside the cubsim tree: it sees only the installed SDK.
cmake_minimum_required(VERSION 3.16)
project(step_counter LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(CubSim REQUIRED)
cubsim_add_plugin(step_counter step_counter.cpp)
