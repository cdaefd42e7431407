#!/usr/bin/env bash
# Inference-only ablations on a finished paper study (README.md beside this file):
#   1. best vs last checkpoint — the study evaluates the best one (evaluation.policy: best, as the authors);
#   2. the e* estimate's sample size — 1000 episodes instead of the study's 100 (e* is a maximum).
# Each evaluation uses the study's own evaluation seed (2000), so "best, 100 episodes" repeats the study's run.
# usage: run.sh STUDY_DIR OUT_DIR [SEED ...]   (seeds default to 0 7; etank on PATH)
set -euo pipefail
study=${1:?usage: run.sh STUDY_DIR OUT_DIR [SEED ...]}
out=${2:?usage: run.sh STUDY_DIR OUT_DIR [SEED ...]}
shift 2
seeds=("$@")
[[ ${#seeds[@]} -eq 0 ]] && seeds=(0 7)
here=$(cd "$(dirname "$0")" && pwd)
mkdir -p "$out"
evaluate() {  # NAME CHECKPOINT EPISODES
  [[ -d $out/$1 ]] && return
  etank evaluate --env pendulum --policy "$2" --episodes "$3" --seed 2000 --log-steps --out "$out/$1" >"$out/$1.log" 2>&1
}
runs=()
for agent in phi_inf phi_e0; do
  for seed in "${seeds[@]}"; do
    checkpoints=$study/train/$agent/seed_$seed/checkpoints
    evaluate "${agent}_best_seed_$seed" "$checkpoints/best" 100
    evaluate "${agent}_last_seed_$seed" "$checkpoints/latest" 100
    evaluate "${agent}_best_1000_seed_$seed" "$checkpoints/best" 1000
    runs+=("$out/${agent}_best_seed_$seed" "$out/${agent}_last_seed_$seed" "$out/${agent}_best_1000_seed_$seed")
  done
done
python3 "$here/analyse.py" "${runs[@]}"
