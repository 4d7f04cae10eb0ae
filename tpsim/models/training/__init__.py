"""Training the networks: the loop, several sources, augmentation, and the self-describing
checkpoints it writes."""
