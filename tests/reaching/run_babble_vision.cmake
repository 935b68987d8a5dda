# A short vision-based babbling run: the hand is found in the eye images with the shipped
# templates, and the point stereo gives must lie near the true hand point; the earlier method
# runs beside it on the same images and must be slower.
include(${CMAKE_CURRENT_LIST_DIR}/run_world.cmake)
run_world(worlds/reaching_babble_vision.world.xml --set babble.postures=16 --set babble.train=false
          --set babble.compare_stereo=true)
string(JSON samples GET ${report} metrics babble samples)
string(JSON median GET ${report} metrics babble vision_error_median_m)
string(JSON speedup GET ${report} metrics babble stereo_speedup)
if(samples LESS 6)
  message(FATAL_ERROR "the hand was found after only ${samples} of 16 postures")
endif()
if(median GREATER 0.03)
  message(FATAL_ERROR "vision's hand point is ${median} m (median) from the true one; above 0.03 m")
endif()
if(speedup LESS 2)
  message(FATAL_ERROR "finding the hand is only ${speedup} times faster than the earlier method")
endif()
if(NOT EXISTS ${OUT}/babbling_vision.csv)
  message(FATAL_ERROR "no babbling_vision.csv in ${OUT}")
endif()
