# The first quarter of campaign.yaml (16 cases): the benchmark compares the master's peak
# memory for 16 and for 64 cases, which must not grow with the cases finished.
floatsweep_campaign: 1
name: bench-campaign-64
base: base.yaml
design: grid
parameters:
  stiffness: {path: connections[hawser].stiffness, values: [934]}                                   # N/m
  amplitude: {path: bodies[fpso].loads[0].harmonic.amplitude[0], values: [5.0e4, 1.0e5, 1.5e5, 2.0e5]}  # N
  mean_load: {path: bodies[shuttle].loads[0].constant[0], values: [-2.5e4, -5.0e4, -7.5e4, -1.0e5]}     # N
