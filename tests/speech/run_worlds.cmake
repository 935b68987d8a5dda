# A small corpus (20 words plus unknown words, 4 accents x 3 variants), the evaluation world
# with shortened training, then the listening world hearing one held-out utterance.
file(REMOVE_RECURSE ${OUT})
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${ARGN} failed (${status}):\n${out}\n${err}")
  endif()
  set(last_output "${out}${err}" PARENT_SCOPE)
endfunction()

# Runs the evaluation world with ARGS into OUT/NAME: `report` is its report, and each of KEYS
# (as PREFIX then the key, when given) is set to the figure the report gives under
# metrics.speech_eval.
function(evaluate name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "PREFIX" "KEYS;ARGS")
  run(${CUBSIM} run ${EVAL_WORLD} ${arg_ARGS} --report ${OUT}/${name}.json --output ${OUT}/${name})
  file(READ ${OUT}/${name}.json json)
  set(report "${json}" PARENT_SCOPE)
  foreach(key ${arg_KEYS})
    string(JSON value GET ${json} metrics speech_eval ${key})
    set(${arg_PREFIX}${key} "${value}" PARENT_SCOPE)
  endforeach()
endfunction()

run(${CORPUS_TOOL} --out ${OUT}/corpus --vocabulary words
    --accents en-gb,en-us,en-gb-x-rp,en-029 --variants m1,f2,m3)
evaluate(eval
         KEYS utterances accuracy rejected_unknown_fraction som_feature_performance
              rnnpb_final_square_error ms_per_second_of_audio accuracy_in_noise
              accuracy_ci95_low accuracy_ci95_high rejected_unknown_fraction_ci95_low
              rejected_unknown_fraction_ci95_high
         ARGS --set speech_eval.corpus=${OUT}/corpus
              --set speech_eval.epochs=600 --set speech_eval.som_cycles=20
              --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3)
# 6 held-out voices (en-029 with any variant, or variant m3) x 30 words.
if(NOT utterances EQUAL 180)
  message(FATAL_ERROR "evaluated ${utterances} utterances, expected 180")
endif()
# Chance is 1/20; the shortened training must still do far better, fast enough for real time.
if(accuracy LESS 0.15 OR ms_per_second_of_audio GREATER 50 OR som_feature_performance LESS 0.8)
  message(FATAL_ERROR "accuracy ${accuracy}, ${ms_per_second_of_audio} ms/s, SOM ${som_feature_performance}")
endif()
# The exact 95 % intervals (fraction_interval.hpp) hold their figures.
if(accuracy_ci95_low GREATER accuracy OR accuracy_ci95_high LESS accuracy
   OR accuracy_ci95_high LESS accuracy_ci95_low
   OR rejected_unknown_fraction_ci95_low GREATER rejected_unknown_fraction
   OR rejected_unknown_fraction_ci95_high LESS rejected_unknown_fraction)
  message(FATAL_ERROR "intervals: accuracy ${accuracy} in [${accuracy_ci95_low}, "
                      "${accuracy_ci95_high}], unknown rejected ${rejected_unknown_fraction} in "
                      "[${rejected_unknown_fraction_ci95_low}, ${rejected_unknown_fraction_ci95_high}]")
endif()
foreach(file speech_words.png speech_words.speech-model)
  if(NOT EXISTS ${OUT}/eval/${file})
    message(FATAL_ERROR "no ${file} in ${OUT}/eval")
  endif()
endforeach()

file(GLOB heard ${OUT}/corpus/ball__en-029+m1-*.wav)
run(${CUBSIM} run ${LISTEN_WORLD} --duration 3 --set speech.model=${OUT}/eval/speech_words.speech-model
    "--set" "microphone.utterances=1.0:${heard}" --report ${OUT}/listen.json --output ${OUT}/listen)
file(READ ${OUT}/listen.json report)
string(JSON blocks GET ${report} metrics microphone blocks_published)
string(JSON utterances GET ${report} metrics speech utterances)
# 3 s at 8 kHz in blocks of 1,024: 23 blocks; one utterance heard.
if(NOT blocks EQUAL 23 OR NOT utterances EQUAL 1)
  message(FATAL_ERROR "microphone published ${blocks} blocks, speech heard ${utterances} utterances")
endif()

# Beyond the thesis's rule: the trained model evaluated again with the word chosen by error plus
# distance to one template mean per training accent (3 accents x 20 words), and rejected by the
# combined threshold.
evaluate(combined
         KEYS accuracy_without_rejection template_means combined_rejection
         ARGS --set speech_eval.corpus=${OUT}/corpus
              --set speech_eval.model=${OUT}/eval/speech_words.speech-model
              --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3
              --set speech_eval.template_margin=1.0 --set speech_eval.template_weight=1
              --set speech_eval.template_groups=accent
              --set speech_eval.combined_rejection_quantile=0.99)
if(NOT template_means EQUAL 60 OR accuracy_without_rejection LESS 0.15
   OR NOT combined_rejection GREATER 0)
  message(FATAL_ERROR "combined rule: ${template_means} means, accuracy "
                      "${accuracy_without_rejection}, threshold ${combined_rejection}")
endif()

# The rule chosen on validation voices (variant f2 of the 3 training accents), the templates the
# time-warped distance to the 3 nearest training voices, refitted on all 6 training voices
# (6 x 20 trajectories); the chosen rule rejects at least 0.9 of the validation voices' unknown
# words, and a split leaving no voice to fit on is refused naming the validation setting.
set(validated_rule_args --set speech_eval.corpus=${OUT}/corpus
    --set speech_eval.model=${OUT}/eval/speech_words.speech-model
    --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3
    --set speech_eval.template_margin=1.0 --set speech_eval.template_groups=voice
    --set speech_eval.template_neighbours=3 --set speech_eval.template_band=1
    --set speech_eval.validation_variants=f2
    --set "speech_eval.validation_template_weights=0 64")
evaluate(validated
         KEYS validation_accuracy validation_rejected_unknown_fraction template_means template_band
              accuracy_without_rejection template_weight
         ARGS ${validated_rule_args}
              --set speech_eval.scores_csv=${OUT}/validated_scores.csv)
if(NOT template_means EQUAL 120 OR NOT template_band EQUAL 1 OR validation_accuracy LESS 0.1
   OR validation_rejected_unknown_fraction LESS 0.9 OR accuracy_without_rejection LESS 0.15
   OR NOT (template_weight EQUAL 0 OR template_weight EQUAL 64))
  message(FATAL_ERROR "validated rule: ${template_means} means, band ${template_band}, "
                      "validation ${validation_accuracy} / ${validation_rejected_unknown_fraction}, "
                      "held out ${accuracy_without_rejection}, weight ${template_weight}")
endif()
# The scores CSV holds the validation utterances' scores too (the f2 voice: 20 known words and
# 10 unknown ones, 20 words' error and template distance each, then the nearest filler's
# distance: inf without fillers), to choose rules afterwards.
file(STRINGS ${OUT}/validated_scores.csv validation_known REGEX "^validation_known,en-gb\\+f2")
file(STRINGS ${OUT}/validated_scores.csv validation_unknown REGEX "^validation_unknown,en-gb\\+f2-[^,]*,20,")
list(LENGTH validation_known known_rows)
list(LENGTH validation_unknown unknown_rows)
list(GET validation_known 0 first_row)
string(REPLACE "," ";" first_fields "${first_row}")
list(LENGTH first_fields fields)
list(GET first_fields 43 filler_field)
if(NOT known_rows EQUAL 20 OR NOT unknown_rows EQUAL 10 OR NOT fields EQUAL 44
   OR NOT filler_field STREQUAL "inf")
  message(FATAL_ERROR "scores CSV: ${known_rows} validation known rows (20), ${unknown_rows} "
                      "unknown (10), ${fields} fields a row (44), the filler's ${filler_field} "
                      "(inf)")
endif()
# The same rule asked to reject 0.9 of the unknown words in every validation accent (the f2
# voice of each of the 3 training accents): it does in the accent that rejects the fewest, and
# the stricter target recognises no more validation words than the target over all of them.
string(JSON overall_worst GET ${report} metrics speech_eval
       validation_worst_accent_rejected_unknown_fraction)
evaluate(per_accent PREFIX per_accent_
         KEYS validation_accuracy validation_worst_accent_rejected_unknown_fraction
              validation_rejected_unknown_fraction validation_rejection_per_accent
         ARGS ${validated_rule_args} --set speech_eval.validation_rejection_per_accent=true)
if(NOT per_accent_validation_rejection_per_accent EQUAL 1
   OR per_accent_validation_worst_accent_rejected_unknown_fraction LESS 0.9
   OR per_accent_validation_worst_accent_rejected_unknown_fraction GREATER
      per_accent_validation_rejected_unknown_fraction
   OR per_accent_validation_accuracy GREATER validation_accuracy
   OR overall_worst GREATER validation_rejected_unknown_fraction)
  message(FATAL_ERROR "rule per accent: worst accent rejects "
          "${per_accent_validation_worst_accent_rejected_unknown_fraction} (0.9), all "
          "${per_accent_validation_rejected_unknown_fraction}, validation accuracy "
          "${per_accent_validation_accuracy} against ${validation_accuracy} over all accents")
endif()
# Bad values of the rejection target are refused, naming the setting.
foreach(bad "validation_unknown_rejection=1.5" "validation_rejection_per_accent=maybe"
            "validation_rejection_per_accent=true;--set;speech_eval.validation_variants=")
  execute_process(COMMAND ${CUBSIM} run ${EVAL_WORLD} --set speech_eval.corpus=${OUT}/corpus
                  --set speech_eval.model=${OUT}/eval/speech_words.speech-model
                  --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3
                  --set speech_eval.template_margin=1.0 --set speech_eval.validation_variants=f2
                  --set speech_eval.${bad} --output ${OUT}/bad_target RESULT_VARIABLE status
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  string(REGEX MATCH "^[a-z_]+" setting "${bad}")
  if(status EQUAL 0 OR NOT "${out}${err}" MATCHES "${setting}")
    message(FATAL_ERROR "speech_eval.${bad} was taken or not named:\n${out}\n${err}")
  endif()
endforeach()
execute_process(COMMAND ${CUBSIM} run ${EVAL_WORLD} --set speech_eval.corpus=${OUT}/corpus
                --set speech_eval.model=${OUT}/eval/speech_words.speech-model
                --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3
                --set speech_eval.template_margin=1.0 --set speech_eval.validation_variants=f2
                --set "speech_eval.validation_template_weights=1 -2"
                --output ${OUT}/bad_weights RESULT_VARIABLE status OUTPUT_VARIABLE out
                ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT "${out}${err}" MATCHES "validation_template_weights")
  message(FATAL_ERROR "a negative template weight was taken:\n${out}\n${err}")
endif()
execute_process(COMMAND ${CUBSIM} run ${EVAL_WORLD} --set speech_eval.corpus=${OUT}/corpus
                --set speech_eval.model=${OUT}/eval/speech_words.speech-model
                --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3
                --set speech_eval.template_margin=1.0 --set speech_eval.validation_variants=m1,f2
                --output ${OUT}/no_fit RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(status EQUAL 0 OR NOT "${out}${err}" MATCHES "validation")
  message(FATAL_ERROR "a validation split without fitting voices was taken:\n${out}\n${err}")
endif()

# Fillers (Vocabulary::fillers): asked of a corpus without them, the evaluation says how to make
# them; the corpus tool says them in the training voices only (the default held-out accents and
# variants, en-029 among them, get none).
# A run that must fail with a message matching `pattern`.
function(expect_refused what pattern)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(status EQUAL 0 OR NOT "${out}${err}" MATCHES "${pattern}")
    message(FATAL_ERROR "${what} was taken or not explained:\n${out}\n${err}")
  endif()
endfunction()
expect_refused("fillers asked of a corpus without them" "speech_corpus --fillers 1"
               ${CUBSIM} run ${EVAL_WORLD} ${validated_rule_args}
               --set speech_eval.fillers=true --output ${OUT}/no_fillers)
run(${CORPUS_TOOL} --out ${OUT}/corpus --vocabulary words --accents en-gb,en-us,en-gb-x-rp,en-029
    --variants m1,f2,m3 --fillers 1)
file(GLOB cat_files ${OUT}/corpus/cat__*.wav)
file(GLOB held_out_cats ${OUT}/corpus/cat__en-029*.wav)
list(LENGTH cat_files cat_count)
list(LENGTH held_out_cats held_out_cat_count)
if(NOT cat_count EQUAL 9 OR NOT held_out_cat_count EQUAL 0)
  message(FATAL_ERROR "fillers: 'cat' in ${cat_count} voices (9), ${held_out_cat_count} of en-029")
endif()
# The rule chosen with the fillers of the 4 fitting voices, refitted with those of all 6
# training voices (m3 is held out in this split): 6 x 60 filler templates.
evaluate(fillers
         KEYS filler_templates filler_rejection validation_rejected_unknown_fraction
              rejected_by_filler_unknown_fraction
         ARGS ${validated_rule_args} --set speech_eval.fillers=true)
if(NOT filler_templates EQUAL 360 OR filler_rejection LESS 0 OR filler_rejection GREATER 1.2
   OR validation_rejected_unknown_fraction LESS 0.9)
  message(FATAL_ERROR "fillers: ${filler_templates} templates (360), rejection ${filler_rejection}, "
                      "validation rejects ${validation_rejected_unknown_fraction}")
endif()
# Near words: 2 per word (one sound changed, dropped or added), said as fillers by the 9 voices
# the corpus tool does not hold out, their phonemes in near_words.txt; the evaluation takes them
# as fillers (the 6 training voices of this split x (60 + 40)). Near words of phrases are refused.
file(COPY ${OUT}/corpus/ DESTINATION ${OUT}/near)
run(${CORPUS_TOOL} --out ${OUT}/near --vocabulary words --accents en-gb,en-us,en-gb-x-rp,en-029
    --variants m1,f2,m3 --near-words 2)
file(GLOB near_files ${OUT}/near/near-*.wav)
file(GLOB held_out_near ${OUT}/near/near-*__en-029*.wav)
file(STRINGS ${OUT}/near/near_words.txt near_index)
list(LENGTH near_files near_count)
list(LENGTH held_out_near held_out_near_count)
list(LENGTH near_index near_index_count)
if(NOT near_count EQUAL 360 OR NOT held_out_near_count EQUAL 0 OR NOT near_index_count EQUAL 40)
  message(FATAL_ERROR "near words: ${near_count} files (360), ${held_out_near_count} of en-029, "
                      "${near_index_count} in the index (40)")
endif()
evaluate(near KEYS filler_templates ARGS ${validated_rule_args} --set speech_eval.fillers=true
         --set speech_eval.corpus=${OUT}/near)
if(NOT filler_templates EQUAL 600)
  message(FATAL_ERROR "near words: ${filler_templates} filler templates (600)")
endif()
expect_refused("near words of phrases" "not one word"
               ${CORPUS_TOOL} --out ${OUT}/near_phrases --vocabulary phrases --accents en-gb
               --variants m1 --near-words 2)
# The template projection (TemplateProjection): 8 discriminant directions of c0-c12, the filler
# words among its classes. The saved model, heard again as it is (no refit), keeps the
# projection and hears the held-out voices alike; a projection of the SOM trajectory is refused.
set(projected_args ${validated_rule_args} --set speech_eval.fillers=true
    --set speech_eval.template_features=cepstra --set speech_eval.template_cepstra=13
    --set speech_eval.template_projection=8 --set speech_eval.template_projection_fillers=true)
evaluate(projected
         KEYS template_projection_dimensions accuracy validation_rejected_unknown_fraction
         ARGS ${projected_args})
# The model a run saved in OUT/NAME, heard again as it is: its report in `report`.
function(hear_saved_model name)
  evaluate(${name}_again ARGS --set speech_eval.corpus=${OUT}/corpus
           --set speech_eval.model=${OUT}/${name}/speech_words.speech-model
           --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3)
  set(report "${report}" PARENT_SCOPE)
endfunction()
hear_saved_model(projected)
string(JSON again_dimensions GET ${report} metrics speech_eval template_projection_dimensions)
string(JSON again_accuracy GET ${report} metrics speech_eval accuracy)
if(NOT template_projection_dimensions EQUAL 8 OR NOT again_dimensions EQUAL 8
   OR NOT again_accuracy EQUAL accuracy OR validation_rejected_unknown_fraction LESS 0.9)
  message(FATAL_ERROR "projection: ${template_projection_dimensions} directions (8), reloaded "
                      "${again_dimensions} hearing ${again_accuracy} against ${accuracy}, "
                      "validation rejects ${validation_rejected_unknown_fraction}")
endif()
expect_refused("a projection of the SOM trajectory" "template_projection"
               ${CUBSIM} run ${EVAL_WORLD} ${validated_rule_args}
               --set speech_eval.template_projection=2 --output ${OUT}/bad_projection)
expect_refused("filler classes without fillers" "template_projection_fillers"
               ${CUBSIM} run ${EVAL_WORLD} ${validated_rule_args}
               --set speech_eval.template_features=cepstra --set speech_eval.template_cepstra=13
               --set speech_eval.template_projection=8
               --set speech_eval.template_projection_fillers=true --output ${OUT}/bad_classes)
# The projection over phoneme classes: each step of each training utterance and filler is a
# sample of the phoneme espeak-ng said at its centre, read from the .phonemes file the corpus
# generator wrote beside each WAV file. A training file without one, or with a broken one, is
# refused naming the file (and the line); so is a class kind that does not exist.
evaluate(phoneme_classes
         KEYS template_projection_dimensions template_projection_phoneme_classes
              validation_rejected_unknown_fraction
         ARGS ${projected_args} --set speech_eval.template_projection_classes=phonemes)
if(NOT template_projection_dimensions EQUAL 8 OR template_projection_phoneme_classes LESS 30
   OR template_projection_phoneme_classes GREATER 80 OR validation_rejected_unknown_fraction LESS 0.9)
  message(FATAL_ERROR "phoneme classes: ${template_projection_dimensions} directions (8), "
                      "${template_projection_phoneme_classes} phonemes (30 to 80), validation "
                      "rejects ${validation_rejected_unknown_fraction}")
endif()
file(COPY ${OUT}/corpus/ DESTINATION ${OUT}/no_alignment)
file(GLOB unaligned ${OUT}/no_alignment/cat__en-gb+m1-*.phonemes)
file(REMOVE ${unaligned})
expect_refused("a training file without its alignment" "cat__en-gb\+m1-.*no phoneme alignment"
               ${CUBSIM} run ${EVAL_WORLD} ${projected_args}
               --set speech_eval.corpus=${OUT}/no_alignment
               --set speech_eval.template_projection_classes=phonemes --output ${OUT}/no_alignment_run)
file(COPY ${OUT}/corpus/ DESTINATION ${OUT}/bad_alignment)
file(GLOB misaligned ${OUT}/bad_alignment/ball__en-us+f2-*.phonemes)
file(APPEND ${misaligned} "0.1 0.05 b\n")
expect_refused("a broken alignment" "ball__en-us\+f2-.*phonemes:[0-9]+: the phoneme ends before"
               ${CUBSIM} run ${EVAL_WORLD} ${projected_args}
               --set speech_eval.corpus=${OUT}/bad_alignment
               --set speech_eval.template_projection_classes=phonemes --output ${OUT}/bad_alignment_run)
expect_refused("an unknown kind of projection classes" "template_projection_classes.*syllables"
               ${CUBSIM} run ${EVAL_WORLD} ${projected_args}
               --set speech_eval.template_projection_classes=syllables --output ${OUT}/bad_kind)
# Leaving one accent out: each of the 3 training accents in turn is scored against the other
# two, so every training utterance (6 voices x 30 words) is a validation utterance.
set(leave_out_args --set speech_eval.corpus=${OUT}/corpus
    --set speech_eval.model=${OUT}/eval/speech_words.speech-model
    --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3
    --set speech_eval.template_margin=1.0 --set speech_eval.template_groups=voice
    --set speech_eval.template_band=1 --set "speech_eval.validation_template_weights=0 64"
    --set speech_eval.validation_leave_one_accent_out=true --set speech_eval.fillers=true)
evaluate(leave_out
         KEYS validation_utterances validation_leave_one_accent_out filler_templates template_means
              validation_rejected_unknown_fraction
         ARGS ${leave_out_args})
if(NOT validation_utterances EQUAL 180 OR NOT validation_leave_one_accent_out EQUAL 1
   OR NOT filler_templates EQUAL 360 OR NOT template_means EQUAL 480
   OR validation_rejected_unknown_fraction LESS 0.9)
  message(FATAL_ERROR "leaving one accent out: ${validation_utterances} validation utterances "
                      "(180), ${filler_templates} filler templates (360), ${template_means} "
                      "means (120 + 360), rejects ${validation_rejected_unknown_fraction}")
endif()
# Validation variants beside leaving one accent out add a fold: f2 held out of every accent, as
# held-out variants are new voices of accents the templates heard. Its 3 voices x 30 words are
# scored again, its unknown words a fourth group that must reject the wanted share too.
evaluate(variant_fold
         KEYS validation_utterances validation_rejection_groups
              validation_worst_accent_rejected_unknown_fraction
         ARGS ${leave_out_args} --set speech_eval.validation_variants=f2
              --set speech_eval.validation_rejection_per_accent=true)
if(NOT validation_utterances EQUAL 270 OR NOT validation_rejection_groups EQUAL 4
   OR validation_worst_accent_rejected_unknown_fraction LESS 0.9)
  message(FATAL_ERROR "variant fold: ${validation_utterances} validation utterances (270), "
                      "${validation_rejection_groups} rejection groups (4), the worst rejects "
                      "${validation_worst_accent_rejected_unknown_fraction}")
endif()
expect_refused("leaving one accent out beside validation accents" "leave-one-accent-out"
               ${CUBSIM} run ${EVAL_WORLD} ${leave_out_args}
               --set speech_eval.validation_accents=en-us --output ${OUT}/bad_fold)
# The rejection verifier (RejectionVerifier), fitted on the folds' scores with the fillers: it
# rejects the wanted share of every validation accent's unknown words, and the saved model, heard
# again as it is, decides by it alike. Without validation voices to fit it on it is refused.
evaluate(verified
         KEYS rejection_verifier accuracy rejected_unknown_fraction
              validation_worst_accent_rejected_unknown_fraction
         ARGS ${leave_out_args}
              --set speech_eval.validation_rejection_per_accent=true
              --set speech_eval.rejection_verifier=true)
hear_saved_model(verified)
string(JSON again_verifier GET ${report} metrics speech_eval rejection_verifier)
string(JSON again_accuracy GET ${report} metrics speech_eval accuracy)
string(JSON again_rejected GET ${report} metrics speech_eval rejected_unknown_fraction)
if(NOT rejection_verifier EQUAL 1 OR NOT again_verifier EQUAL 1
   OR NOT again_accuracy EQUAL accuracy OR NOT again_rejected EQUAL rejected_unknown_fraction
   OR validation_worst_accent_rejected_unknown_fraction LESS 0.9)
  message(FATAL_ERROR "verifier: ${rejection_verifier} (1), reloaded ${again_verifier} hearing "
                      "${again_accuracy} / ${again_rejected} against ${accuracy} / "
                      "${rejected_unknown_fraction}, the worst validation accent rejects "
                      "${validation_worst_accent_rejected_unknown_fraction}")
endif()
# With a term per word (RejectionVerifier::fit): the saved model keeps the 20 terms and hears
# alike again; a ridge of 0, and word terms without a verifier, are refused.
evaluate(verified_words
         KEYS rejection_verifier_word_terms accuracy rejected_unknown_fraction
              validation_worst_accent_rejected_unknown_fraction
         ARGS ${leave_out_args}
              --set speech_eval.validation_rejection_per_accent=true
              --set speech_eval.rejection_verifier=true
              --set speech_eval.rejection_verifier_word_terms=true
              --set speech_eval.rejection_verifier_ridge=1)
hear_saved_model(verified_words)
string(JSON again_terms GET ${report} metrics speech_eval rejection_verifier_word_terms)
string(JSON again_accuracy GET ${report} metrics speech_eval accuracy)
if(NOT rejection_verifier_word_terms EQUAL 20 OR NOT again_terms EQUAL 20
   OR NOT again_accuracy EQUAL accuracy
   OR validation_worst_accent_rejected_unknown_fraction LESS 0.9)
  message(FATAL_ERROR "verifier word terms: ${rejection_verifier_word_terms} (20), reloaded "
                      "${again_terms} hearing ${again_accuracy} against ${accuracy}, the worst "
                      "validation accent rejects ${validation_worst_accent_rejected_unknown_fraction}")
endif()
# A step cap on the templates' distance (TemplateMetric::step_cap): the saved model keeps it and
# hears alike again; a negative cap is refused, naming the parameter.
evaluate(step_capped
         KEYS template_step_cap accuracy rejected_unknown_fraction
         ARGS ${leave_out_args} --set speech_eval.template_step_cap=2.5)
hear_saved_model(step_capped)
string(JSON again_cap GET ${report} metrics speech_eval template_step_cap)
string(JSON again_accuracy GET ${report} metrics speech_eval accuracy)
string(JSON again_rejected GET ${report} metrics speech_eval rejected_unknown_fraction)
if(NOT template_step_cap EQUAL 2.5 OR NOT again_cap EQUAL 2.5
   OR NOT again_accuracy EQUAL accuracy OR NOT again_rejected EQUAL rejected_unknown_fraction)
  message(FATAL_ERROR "step cap: ${template_step_cap} (2.5), reloaded ${again_cap} hearing "
                      "${again_accuracy} / ${again_rejected} against ${accuracy} / "
                      "${rejected_unknown_fraction}")
endif()
expect_refused("a negative step cap" "template_step_cap"
               ${CUBSIM} run ${EVAL_WORLD} ${leave_out_args}
               --set speech_eval.template_step_cap=-1 --output ${OUT}/bad_cap)
expect_refused("a verifier ridge of 0" "rejection_verifier_ridge"
               ${CUBSIM} run ${EVAL_WORLD} ${leave_out_args}
               --set speech_eval.rejection_verifier=true
               --set speech_eval.rejection_verifier_ridge=0 --output ${OUT}/bad_ridge)
expect_refused("word terms without a verifier" "rejection_verifier_word_terms"
               ${CUBSIM} run ${EVAL_WORLD} ${leave_out_args}
               --set speech_eval.rejection_verifier_word_terms=true --output ${OUT}/bad_terms)
expect_refused("a rejection verifier without validation voices" "rejection_verifier"
               ${CUBSIM} run ${EVAL_WORLD} --set speech_eval.corpus=${OUT}/corpus
               --set speech_eval.model=${OUT}/eval/speech_words.speech-model
               --set speech_eval.test_accents=en-029 --set speech_eval.test_variants=m3
               --set speech_eval.template_margin=1.0 --set speech_eval.rejection_verifier=true
               --output ${OUT}/bad_verifier)

# More training material: the 20 words in 3 speeds and pitches of the training voice (the
# first with the 10 unknown words as before), the held-out voice (variant m7) once: 3 x 20 + 10
# + 30 files.
run(${CORPUS_TOOL} --out ${OUT}/renditions --vocabulary words --accents en-gb --variants m1,m7
    --renditions 3 --held-out-variants m7)
file(GLOB files ${OUT}/renditions/*.wav)
file(GLOB m1_ball ${OUT}/renditions/ball__en-gb+m1-*.wav)
list(LENGTH files count)
list(LENGTH m1_ball m1_count)
if(NOT count EQUAL 100 OR NOT m1_count EQUAL 3)
  message(FATAL_ERROR "renditions: ${count} files (expected 100), ${m1_count} of ball in m1")
endif()
execute_process(COMMAND ${CORPUS_TOOL} --out ${OUT}/renditions --vocabulary words --renditions 9
                RESULT_VARIABLE status ERROR_VARIABLE err)
string(FIND "${err}" "--renditions 9" named)
if(status EQUAL 0 OR named EQUAL -1)
  message(FATAL_ERROR "--renditions 9 was not refused by name: ${err}")
endif()

# Mixed accents: the sounds of one training accent, the habits of another. Both mixes of en-gb
# and en-us (80 utterances each: 20 words, 60 fillers) join the final templates, are validated
# by no fold, and are kept out of the en-gb and en-us folds, which would otherwise hear their
# own accent in them: the folds fit on 320 + 320 + 480 utterances, not 3 x 480.
file(COPY ${OUT}/corpus/ DESTINATION ${OUT}/mixed)
run(${CORPUS_TOOL} --out ${OUT}/mixed --vocabulary words --mix-accents en-gb,en-us --variants m1
    --variants-per-mix 1 --fillers 1)
file(GLOB mixed_files ${OUT}/mixed/*~*.wav)
list(LENGTH mixed_files mixed_count)
if(NOT mixed_count EQUAL 160)
  message(FATAL_ERROR "mixed accents: ${mixed_count} files (expected 2 x (20 + 60))")
endif()
evaluate(mixed
         KEYS validation_utterances validation_fold_fit_utterances template_means filler_templates
         ARGS ${leave_out_args} --set speech_eval.corpus=${OUT}/mixed)
if(NOT validation_utterances EQUAL 180 OR NOT validation_fold_fit_utterances EQUAL 1120
   OR NOT template_means EQUAL 640 OR NOT filler_templates EQUAL 480)
  message(FATAL_ERROR "mixed accents: ${validation_utterances} validation utterances (180), folds "
                      "fitted on ${validation_fold_fit_utterances} (1120), ${template_means} "
                      "means (640), ${filler_templates} fillers (480)")
endif()
expect_refused("mixing a held-out accent" "a held-out accent; mix training accents only"
               ${CORPUS_TOOL} --out ${OUT}/mixed_bad --vocabulary words --mix-accents en-gb,en-029)
expect_refused("mixing one accent" "two accents or more"
               ${CORPUS_TOOL} --out ${OUT}/mixed_bad --vocabulary words --mix-accents en-gb)
file(COPY ${OUT}/corpus/ DESTINATION ${OUT}/mixed_held_out)
file(GLOB any_ball ${OUT}/corpus/ball__en-gb+m1-*.wav)
file(COPY_FILE ${any_ball} ${OUT}/mixed_held_out/ball__en-029~en-gb+m1-s140-p40.wav)
expect_refused("a corpus mixing a held-out accent" "held-out accent or variant en-029"
               ${CUBSIM} run ${EVAL_WORLD} ${leave_out_args}
               --set speech_eval.corpus=${OUT}/mixed_held_out --output ${OUT}/mixed_held_out_run)

# Named espeak-ng variants (the seventh round's training voices) are voices like m1; a variant
# espeak-ng does not ship is refused by name rather than said in the plain voice.
run(${CORPUS_TOOL} --out ${OUT}/named --vocabulary commands --accents en-gb --variants adam,klatt)
file(GLOB named_files ${OUT}/named/*__en-gb+adam-*.wav ${OUT}/named/*__en-gb+klatt-*.wav)
list(LENGTH named_files named_count)
if(NOT named_count EQUAL 72)
  message(FATAL_ERROR "named variants: ${named_count} files (expected 2 x (28 + 8))")
endif()
execute_process(COMMAND ${CORPUS_TOOL} --out ${OUT}/named_bad --vocabulary commands
                        --accents en-gb --variants m1,nosuchvariant
                RESULT_VARIABLE status ERROR_VARIABLE err)
string(FIND "${err}" "nosuchvariant" named)
if(status EQUAL 0 OR named EQUAL -1)
  message(FATAL_ERROR "--variants nosuchvariant was not refused by name: ${err}")
endif()
