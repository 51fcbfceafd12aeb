#!/bin/bash
# One shard of an `mpc sweep` grid per task of a Slurm job array (docs/cluster.md).
#
#   MPC_SWEEP_DIR=runs/walker sbatch --array=0-99 tools/slurm/sweep.sbatch --task walker --seeds 0..=9 --methods cem,mppi,ps
#   mpc merge runs/walker
#
# Everything after the script's name is the sweep's own flags, the same on every task.
# Task I of the array plays slice I of the grid (`--shard slurm`: I from
# SLURM_ARRAY_TASK_ID, N from SLURM_ARRAY_TASK_COUNT; number the array from 0) into
# $MPC_SWEEP_DIR/shard-I.jsonl, each cell's line on disk before the next starts. It
# always resumes: submitting the same line again plays only the cells still missing.
#
# Set for your cluster (here, or on the sbatch line, which wins):
#SBATCH --job-name=mpc-sweep
#SBATCH --cpus-per-task=2
#SBATCH --time=02:00:00
#SBATCH --output=mpc-sweep-%A_%a.out
##SBATCH --partition=YOUR_PARTITION
#
# Environment (sbatch passes the submitting shell's on):
#   MPC_SWEEP_DIR  the folder the shards write into (required; shared by every node)
#   MPC            the mpc binary (default: `mpc` on PATH); built against the MuJoCo
#                  the nodes load (MUJOCO_DIR at build time, an rpath to it in the binary)
set -euo pipefail
: "${MPC_SWEEP_DIR:?set MPC_SWEEP_DIR to the folder the shards write into}"
: "${SLURM_ARRAY_TASK_ID:?submit this script as a job array: sbatch --array=0-K}"
mpc="${MPC:-mpc}"
mkdir -p "$MPC_SWEEP_DIR"
# One rollout thread per CPU Slurm gave the task: any thread count gives the same bits,
# and more threads than CPUs only share them.
exec "$mpc" sweep "$@" --threads "${SLURM_CPUS_PER_TASK:-1}" --shard slurm \
  --resume "$MPC_SWEEP_DIR" --out "$MPC_SWEEP_DIR/shard-$SLURM_ARRAY_TASK_ID.jsonl"
