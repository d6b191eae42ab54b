# The paper's regulation on the physical beam: every modal number from the Euler-Bernoulli solver
# for Table 1's beam. Here the tip is non-minimum phase (transfer zeros at +-17.9 and +-35.8 rad/s
# with two modes): the tip first moves the wrong way. Same controller and observer gains as
# paper_regulation.yaml; the design model is the physical first mode.
extends: paper_regulation.yaml
name: physical_regulation
description: Observer-based fixed-time nested SMC on the physical (non-minimum-phase) beam.

model:
  preset: physical
