"""Exchange with other tools: SSP packages."""
