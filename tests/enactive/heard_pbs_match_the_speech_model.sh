#!/usr/bin/env bash
# The shipped heard PBs (plugins/goal_selection/data/heard_pbs_training.csv, what goal selection
# learns from) must be those the shipped speech model infers: the corpus's first voice
# (en-gb+m1-s140-p40, a training voice) says the 28 commands again, the speech model hears them
# again, and each row must be in the shipped file (same word heard, PB within 1e-6). A speech
# model retrained without regenerating the heard PBs and goal selection fails here.
#   heard_pbs_match_the_speech_model.sh SPEECH_CORPUS GOAL_SELECTION_PBS SOURCE_DIR SCRATCH_DIR
set -euo pipefail
corpus_tool=$1 pbs_tool=$2 root=$3 scratch=$4
rm -rf "$scratch" && mkdir -p "$scratch"
"$corpus_tool" --out "$scratch/corpus" --vocabulary commands --accents en-gb --variants m1 \
  > /dev/null
"$pbs_tool" --speech-model "$root/models/commands.speech-model" --corpus "$scratch/corpus" \
  --voices training --out "$scratch/heard.csv" > /dev/null
shipped="$root/plugins/goal_selection/data/heard_pbs_training.csv"
awk -F, -v shipped="$shipped" '
  FNR == 1 { next }
  NR == FNR { pb[$1 FS $2 FS $3 FS $4] = $5 FS $6; next }
  {
    key = $1 FS $2 FS $3 FS $4
    if (!(key in pb)) { print "not in " shipped ": " $0; bad = 1; next }
    split(pb[key], p, FS)
    if ((p[1] - $5) ^ 2 + (p[2] - $6) ^ 2 > 1e-12) { print "another PB in " shipped ": " $0; bad = 1 }
    ++rows
  }
  END {
    if (bad) { print "regenerate the heard PBs and goal selection (plugins/goal_selection/README.md)"; exit 1 }
    if (rows != 28) { print "expected 28 commands heard, got " rows; exit 1 }
  }' "$shipped" "$scratch/heard.csv"
echo "the shipped heard PBs are the speech model's"
