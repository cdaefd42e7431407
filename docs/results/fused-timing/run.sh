#!/usr/bin/env bash
# Issue 13: one real Table I Pendulum run (φ∞, 500k updates) with the fused learner per BLAS kernel, the two
# side by side, one core each. Haswell is the machine's setting; AVX-512 is OpenBLAS's own pick (env -u on that
# command alone).
# usage: run.sh OUT_DIR   (etank on PATH, run from the repository's root)
set -euo pipefail
out=${1:?usage: run.sh OUT_DIR}
mkdir -p "$out"
train() {  # NAME [env -u ...]
  local name=$1
  shift
  "$@" /usr/bin/time -v etank train --config configs/pendulum.yaml --seed 0 --threads 1 --set sac.learner=fused \
    --out "$out/${name}_seed_0" >"$out/$name.log" 2>"$out/$name.time"
}
train haswell env &
train avx512 env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE &
wait
