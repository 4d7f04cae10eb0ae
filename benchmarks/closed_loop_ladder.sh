#!/bin/sh
# The ladder behind results/closed_loop.md at its committed budget: every scenario family with
# perception none and apollo, the seven predictors of tpsim.planning.ladder.LADDER on the same
# seeds 0 .. N-1, then the report. Chunks already under runs/closed_loop/chunks/ are reused (a
# rerun costs only what is missing); from scratch this is about 2.5 CPU hours on one core.
#
#     /work/bin/heavy sh benchmarks/closed_loop_ladder.sh      (or: nice -n 10 sh benchmarks/closed_loop_ladder.sh)
set -e
run() { python -m benchmarks.closed_loop run "$@"; }
N=25   # seeds per cell where no larger run was paid for
# perception in the loop first (the targets are about it)
run --env tpsim/Crossroad-v0 --family left_turn --observation apollo --episodes 300
run --env tpsim/StreetPredict-v0 --family pedestrian_stepout --observation apollo --episodes 50
run --env tpsim/IntersectionPredict-v0 --family left_turn --observation apollo --episodes $N
run --env tpsim/MergePredict-v0 --family dense_merge --observation apollo --episodes $N
run --env tpsim/MergePredict-v0 --family cyclist_merge --observation apollo --episodes $N
# exact perception
run --env tpsim/Crossroad-v0 --family left_turn --observation none --episodes $N
run --env tpsim/StreetPredict-v0 --family pedestrian_stepout --observation none --episodes $N
run --env tpsim/IntersectionPredict-v0 --family left_turn --observation none --episodes $N
run --env tpsim/MergePredict-v0 --family dense_merge --observation none --episodes $N
run --env tpsim/MergePredict-v0 --family cyclist_merge --observation none --episodes $N
python -m benchmarks.closed_loop report
