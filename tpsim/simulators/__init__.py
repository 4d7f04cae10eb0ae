"""Simulated traffic (SUMO, highway-env) logged into the trajectory format."""
