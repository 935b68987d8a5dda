# Runs the NMFT world with simulation 2 and checks the report's figures and the plot.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CUBSIM} run ${WORLD} --set nmft.simulation=2 --report ${OUT}/r.json
                        --output ${OUT}
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "cubsim run failed (${status}):\n${out}\n${err}")
endif()
file(READ ${OUT}/r.json report)
string(JSON models GET ${report} metrics nmft models_found)
string(JSON matched GET ${report} metrics nmft matched_fraction)
string(JSON objects GET ${report} metrics nmft objects)
if(NOT models EQUAL 5 OR NOT matched EQUAL 1 OR NOT objects EQUAL 5)
  message(FATAL_ERROR "simulation 2 found ${models} models, matched ${matched} of ${objects} postures")
endif()
if(NOT EXISTS ${OUT}/nmft_simulation_2.png)
  message(FATAL_ERROR "no field plot in ${OUT}")
endif()
