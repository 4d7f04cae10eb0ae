#!/bin/sh
# The ladder behind results/closed_loop.md at its committed budget: the seven predictors of
# tpsim.planning.ladder.LADDER on the same seeds 0 .. N-1 of each scenario family, with perception
# apollo (every family) and none (the crossroad), then the report. Chunks already under
# runs/closed_loop/chunks/ are reused, so a rerun costs only what is missing. ALL=1 adds perception
# none on the other families (about 20 more CPU minutes at N=25).
#
#     /work/bin/heavy sh benchmarks/closed_loop_ladder.sh      (or: nice -n 10 sh benchmarks/closed_loop_ladder.sh)
set -e
run() { python -m benchmarks.closed_loop run "$@"; }
N=25   # seeds per cell where no larger run was paid for
# perception in the loop first (the targets are about it)
run --env tpsim/Crossroad-v0 --family left_turn --observation apollo --episodes 300
run --env tpsim/StreetPredict-v0 --family pedestrian_stepout --observation apollo --episodes $N
run --env tpsim/MergePredict-v0 --family dense_merge --observation apollo --episodes $N
run --env tpsim/MergePredict-v0 --family cyclist_merge --observation apollo --episodes $N
run --env tpsim/IntersectionPredict-v0 --family left_turn --observation apollo --episodes $N
# exact perception: the oracle's targets (completion >= 0.9, at fault <= 0.02)
run --env tpsim/Crossroad-v0 --family left_turn --observation none --episodes $N
if [ "${ALL:-0}" = 1 ]; then
    run --env tpsim/StreetPredict-v0 --family pedestrian_stepout --observation none --episodes $N
    run --env tpsim/MergePredict-v0 --family dense_merge --observation none --episodes $N
    run --env tpsim/MergePredict-v0 --family cyclist_merge --observation none --episodes $N
    run --env tpsim/IntersectionPredict-v0 --family left_turn --observation none --episodes $N
fi
python -m benchmarks.closed_loop report
