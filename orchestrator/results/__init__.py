"""What a run produces: the recorder and its CSV sink, the MAT file, metrics, plots."""
