"""Studies over many runs: sweeps and their executors and plots, benchmarks."""
