# Broken parameters and model files stop the run at once with a message naming the problem
# (a truncated or corrupted model file is refused in grasp_policy_test).
function(expect_refused why pattern)
  execute_process(COMMAND ${CUBSIM} run ${SOURCE}/worlds/${world} --duration 0.1
                          --output ${OUT} ${ARGN}
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err TIMEOUT 60)
  if(status EQUAL 0)
    message(FATAL_ERROR "${why}: the run succeeded")
  endif()
  if(NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "${why}: the message does not match '${pattern}':\n${out}\n${err}")
  endif()
endfunction()

set(world grasping_eval.world.xml)
file(REMOVE_RECURSE ${OUT})
file(MAKE_DIRECTORY ${OUT})
expect_refused("missing model" "does not exist; train one"
               --set grasping.model=${OUT}/no_such.model)
file(WRITE ${OUT}/garbage.model "this is not a model")
expect_refused("garbage model" "garbage.model" --set grasping.model=${OUT}/garbage.model)
expect_refused("left hand spelled wrong" "'hand' = 'middle': use right or left"
               --set grasping.hand=middle)
expect_refused("odd offsets" "'offsets' needs pairs" --set "grasping_eval.offsets=0 0 0.01")
expect_refused("unknown object" "no object 'unicorn'" --set grasping_eval.objects=unicorn)
expect_refused("bad mode" "'mode' = 'play'" --set grasping_eval.mode=play)
expect_refused("bad closure" "fixed_closure needs 8 numbers" --set "grasping.fixed_closure=1 1")
expect_refused("no A_R-P pass" "passes in 1..1000" --set grasping.passes=0)
expect_refused("unknown table top" "'support': the world has no object 'plank'"
               --set grasping_eval.support=plank)
expect_refused("table top that is a test object" "is also one of the 'objects'"
               --set grasping_eval.support=cube)
expect_refused("table-top schedule without a table top" "need a 'support'"
               --set grasping_eval.support_objects=cube)
set(world grasping_eval_table.world.xml)
expect_refused("table-top object not tested" "'support_objects': 'box' is not one of"
               --set grasping_eval_table.objects=cube
               --set grasping_eval_table.support_objects=box)
expect_refused("no table-top round" "'support_every' must be >= 1"
               --set grasping_eval_table.support_every=0)
expect_refused("table-top offsets outside the hand" "beyond 3 cm across or 4 cm along"
               --set "grasping_eval_table.support_offsets=0 0.05")
set(world grasping_eval.world.xml)
expect_refused("lying object not tested" "'lying_objects': 'unicorn' is not one of"
               --set grasping_eval.lying_objects=unicorn)
set(world grasping_train.world.xml)
expect_refused("table pose of the wrong length" "'support_arm' needs 7 numbers"
               --set "grasping_train.support_arm=1 2 3")
expect_refused("table pose without an arm client" "needs a 'support' .* and an 'arm_client'"
               --set grasping_train.arm_client=)
expect_refused("arm and carry clients differ" "must name the same"
               --set grasping_train.carry_client=experiment --set grasping_train.arm_client=reaching)
expect_refused("table pose at no speed" "'posing_speed' must be > 0"
               --set grasping_train.posing_speed=0)
set(world grasping_eval.world.xml)
expect_refused("negative stop window" "'stopped_window' must be a number >= 0"
               --set grasping.stopped_window=-0.1)
expect_refused("stop window as long as the motion limit"
               "'stopped_window' .* must be shorter than 'max_motion_time'"
               --set grasping.stopped_window=3)
