#!/bin/bash
# A railwave sweep as a Slurm job array: task I of N computes shard I/N of
# the sweep into sweep.shard-I.csv; a requeued or restarted task goes on
# from its journal (--resume). When every task has finished, merge:
#
#   jobid=$(sbatch --parsable assets/slurm/sweep-array.sh)
#   sbatch --dependency=afterok:$jobid --wrap "bash assets/slurm/sweep-array.sh merge"
#
# which writes sweep.csv, byte for byte the sweep run whole on one machine.
# The same study on a laptop is the sweep line below without --shard.
#
# Environment: RAILWAVE (the program; default railwave on PATH), SWEEP_OUT
# (the files' prefix; default sweep), SWEEP_ARGS (the sweep's options,
# replacing the study below).
#SBATCH --job-name=railwave-sweep
#SBATCH --array=0-7
#SBATCH --cpus-per-task=2
#SBATCH --time=04:00:00
#SBATCH --output=railwave-sweep-%A_%a.log
set -euo pipefail

railwave=${RAILWAVE:-railwave}
out=${SWEEP_OUT:-sweep}
# the study: the three locomotives, both seasons, 60-160 km/h every 5, on
# an FRA class 4 profile with dipped joints every 25 m, coupled vehicle
if [[ -n ${SWEEP_ARGS:-} ]]; then
	read -r -a study <<<"$SWEEP_ARGS"
else
	study=(--model vehicle --vehicles A,C,D --seasons summer,winter --speeds 60:160:5
		--track-class FRA4 --joints 25 --joint-dip 3)
fi

if [[ ${1:-} == merge ]]; then
	shopt -s nullglob
	files=("$out".shard-*.csv)
	exec "$railwave" merge --out "$out.csv" "${files[@]}"
fi

: "${SLURM_ARRAY_TASK_ID:?submit with sbatch (or set SLURM_ARRAY_TASK_ID and SLURM_ARRAY_TASK_COUNT)}"
count=${SLURM_ARRAY_TASK_COUNT:-$((SLURM_ARRAY_TASK_MAX - SLURM_ARRAY_TASK_MIN + 1))}
exec "$railwave" sweep "${study[@]}" --shard "$SLURM_ARRAY_TASK_ID/$count" \
	--out "$out.shard-$SLURM_ARRAY_TASK_ID.csv" --resume
