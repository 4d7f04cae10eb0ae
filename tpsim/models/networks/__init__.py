"""The learned models' networks: TrafficPredict and its ablations, the paper's baselines, the
direct forecasters, their shared layers and how each kind is built."""
