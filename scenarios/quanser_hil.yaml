# quanser_regulation.yaml through the HIL bridge: the rig is the emulator running the QuanserRFL
# FMU in real time with encoder quantization done by the FMU itself. For the real rig, give the
# QUARC/real-time target's address instead of the emulator (docs/hil-protocol.md).
extends: quanser_regulation.yaml
name: quanser_hil
description: Proposed controller on the Quanser rig model, over the HIL protocol at 1 kHz.

slaves:
  plant:
    type: hil
    fmu: builtin:QuanserRFL
    hil:
      emulator: {plant: "builtin:QuanserRFL", rate: 1000}
      watchdog: {misses: 20, timeout: 0.1}
