#!/bin/bash
# Asserts that two curve.csv files agree bit for bit in every column but wall_s (the 9th; the
# DEM work of a step, dem_steps and dem_evaluations, must agree too): the rank-count
# independence and restart equivalence of DESIGN.md.
set -euo pipefail
a=$1 b=$2
[ -s "$a" ] && [ -s "$b" ] || { echo "missing or empty: $a $b" >&2; exit 1; }
if ! diff <(cut -d, -f1-8,10- "$a") <(cut -d, -f1-8,10- "$b"); then
  echo "curves differ: $a $b" >&2
  exit 1
fi
rows=$(($(wc -l < "$a") - 1))
[ "$rows" -ge 2 ] || { echo "only $rows rows in $a" >&2; exit 1; }
echo "identical: $rows rows"
