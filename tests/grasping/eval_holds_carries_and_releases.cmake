# The controller with a closing that fits these objects (the scripted baseline posture)
# holds the 4 cm cube and the ball for 250 ticks, keeps each while the arm moves at 30 deg/s, and
# lets go on `release` (the object falls out of the hand). The evaluation world loads the
# shipped model, so attempts_trained must be there too.
include(${CMAKE_CURRENT_LIST_DIR}/run_grasping.cmake)
run_grasping_world(grasping_eval.world.xml --set grasping_eval.objects=cube\ ball
                   --set grasping_eval.repeats=1 --set "grasping_eval.offsets=0 0"
                   --set "grasping.fixed_closure=1 0.3 0.6 1 0.5 1 0.5 1")
string(JSON trained GET ${report} metrics grasping_eval attempts_trained)
expect_at_least("attempts_trained" ${trained} 1)
foreach(object cube ball)
  foreach(figure success_rate carry_success_rate release_rate)
    string(JSON value GET ${report} metrics grasping_eval ${object} ${figure})
    expect_at_least("${object} ${figure}" ${value} 1)
  endforeach()
endforeach()
foreach(file attempts.csv reward_per_attempt.png objects_used_grabbed_lost.png)
  if(NOT EXISTS ${OUT}/${file})
    message(FATAL_ERROR "the evaluation wrote no ${file} into ${OUT}")
  endif()
endforeach()
