#!/bin/sh
# Runs a study under `mpirun -n 2` (FRATE_MPI, the frate_mpi command) and in
# one process (FRATE, the plain command; FRATE_MPI when not given) and requires
# the two study.csv files to be identical. Exit 77 (ctest: skipped) when the
# command has no sweep subcommand.
# usage: mpi_compare.sh FRATE_MPI MPIEXEC DECK STUDY OUT [FRATE]
set -u
FRATE_MPI=$1 MPIEXEC=$2 DECK=$3 STUDY=$4 OUT=$5 FRATE=${6:-$1}
if ! "$FRATE_MPI" sweep --help 2>&1 | grep -q "STUDY\|study"; then
  echo "skipped: $FRATE has no sweep subcommand (app/main.cpp must call add_sweep_command)"
  exit 77
fi
rm -rf "$OUT"
"$MPIEXEC" --allow-run-as-root --oversubscribe -n 2 \
  "$FRATE_MPI" sweep "$DECK" "$STUDY" --out "$OUT/mpi" --jobs 1 --no-progress || { echo "mpirun -n 2 frate_mpi sweep failed"; exit 1; }
"$FRATE" sweep "$DECK" "$STUDY" --out "$OUT/single" --jobs 2 --no-progress || { echo "frate sweep failed"; exit 1; }
if ! cmp "$OUT/mpi/study.csv" "$OUT/single/study.csv"; then
  echo "study.csv differs between 2 ranks and 1 process:"
  diff "$OUT/mpi/study.csv" "$OUT/single/study.csv"
  exit 1
fi
rows=$(($(wc -l < "$OUT/single/study.csv") - 1))
ok=$(grep -c ',ok,' "$OUT/single/study.csv")
echo "2 ranks and 1 process agree on all $rows cases ($ok ok)"
[ "$ok" -eq "$rows" ] || { echo "some cases failed"; exit 1; }
