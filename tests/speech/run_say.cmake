# The microphone speaks a command with espeak-ng (`say`), in a voice held out of the shipped
# model's training, and the speech plugin with models/commands.speech-model hears it. Broken
# `say` values stop the run with a message naming the parameter.
file(REMOVE_RECURSE ${OUT})
execute_process(COMMAND ${CUBSIM} run ${LISTEN_WORLD} --duration 5
                  --set speech.model=models/commands.speech-model
                  "--set" "microphone.say=1.33|en-gb-x-gbcwmd+m3|drop blue cube into basket"
                  --report ${OUT}/say.json --output ${OUT}/say
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "the spoken command did not run (${status}):\n${out}\n${err}")
endif()
file(READ ${OUT}/say.json report)
string(JSON utterances GET ${report} metrics speech utterances)
string(JSON recognised GET ${report} metrics speech recognised)
if(NOT utterances EQUAL 1 OR NOT recognised EQUAL 1)
  message(FATAL_ERROR "heard ${utterances} utterances, recognised ${recognised}:\n${out}\n${err}")
endif()
string(FIND "${out}${err}" "heard 'drop blue cube into basket'" found)
if(found EQUAL -1)
  message(FATAL_ERROR "the command was not heard right:\n${out}\n${err}")
endif()

foreach(broken "1.0|en-gb+m3" "later|en-gb+m3|ball" "1.0|en-gb+m3|" "1.0|zz-nowhere+m3|ball")
  execute_process(COMMAND ${CUBSIM} run ${LISTEN_WORLD} --duration 1
                    --set speech.model=models/commands.speech-model
                    "--set" "microphone.say=${broken}"
                  RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(FIND "${out}${err}" "parameter 'say'" named)
  if(status EQUAL 0 OR named EQUAL -1)
    message(FATAL_ERROR "say='${broken}' gave status ${status} without naming 'say':\n${out}\n${err}")
  endif()
endforeach()
