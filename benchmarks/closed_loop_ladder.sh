#!/bin/sh
# The ladder behind results/closed_loop.md at its committed budget: the predictors of
# tpsim.planning.ladder.LADDER on the same seeds 0 .. N-1 of each scenario family, with perception
# apollo (every family) and none (the oracle's targets), then the report. A cell whose file under
# results/closed_loop/cells/ already has its episode count is kept, and chunks already under
# runs/closed_loop/chunks/ are reused, so a rerun costs only what is missing (delete a cell's file
# to rerun it). ALL=1 adds the whole ladder with perception none on the highway-env families.
#
#   /work/bin/heavy sh benchmarks/closed_loop_ladder.sh
#   (or: nice -n 10 sh benchmarks/closed_loop_ladder.sh)
set -e
run() { python -m benchmarks.closed_loop run "$@"; }
N=25     # seeds per cell where no larger run was paid for
BIG=300  # seeds where a family can show a difference between predictors
FIVE="--predictor oracle --predictor trafficpredict --predictor kalman --predictor cv --predictor none"
# perception in the loop first (the targets are about it)
run --env tpsim/Crossroad-v0 --family left_turn --observation apollo --episodes $BIG
run --env tpsim/IntersectionPredict-v0 --family left_turn --observation apollo --episodes $N
run --env tpsim/MergePredict-v0 --family dense_merge --observation apollo --episodes $N
run --env tpsim/MergePredict-v0 --family cyclist_merge --observation apollo --episodes $N
run --env tpsim/StreetPredict-v0 --family pedestrian_stepout --observation apollo --episodes $N \
    --predictor cv+noise0.5 --predictor cv+noise1
# exact perception: the oracle's targets (completion >= 0.9, at fault <= 0.02) on every family
run --env tpsim/Crossroad-v0 --family left_turn --observation none --episodes $N
for fam in "StreetPredict-v0 pedestrian_stepout" "IntersectionPredict-v0 left_turn" \
    "MergePredict-v0 dense_merge" "MergePredict-v0 cyclist_merge"; do
    set -- $fam
    if [ "${ALL:-0}" = 1 ]; then
        run --env "tpsim/$1" --family "$2" --observation none --episodes $N
    else
        run --env "tpsim/$1" --family "$2" --observation none --episodes $N --predictor oracle
    fi
done
# the street step-out can tell predictors apart at BIG seeds: five rungs, in stages of 100 seeds
# (each stage's cells are complete; the next reuses its chunks)
for n in 100 200 $BIG; do
    run --env tpsim/StreetPredict-v0 --family pedestrian_stepout --observation apollo \
        --episodes $n $FIVE
done
python -m benchmarks.closed_loop report
