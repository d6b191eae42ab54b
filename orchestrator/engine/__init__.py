"""The co-simulation engine: the slave interface, the connection graph, the stepping master, events, pacing."""
