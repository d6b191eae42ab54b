"""Running a scenario end to end: output folder, recording, events, pacing, metrics, plots, run.log."""
