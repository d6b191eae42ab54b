"""The hardware bridge over DCP 1.0: PDUs, slave descriptions, the master (type: dcp) and our slave."""
