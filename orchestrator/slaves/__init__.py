"""Slaves behind the one interface: Python classes, signal sources, FMUs (fmu/) and the hardware bridge (hil/)."""
