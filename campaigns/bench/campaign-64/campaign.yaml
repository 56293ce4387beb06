# Campaign benchmark (scripts/bench.py): 4 hawser stiffnesses x 4 amplitudes of the FPSO's
# slow surge force x 4 mean pulls on the shuttle = 64 short cases of the quick-start model.
floatsweep_campaign: 1
name: bench-campaign-64
base: base.yaml
design: grid
parameters:
  stiffness: {path: connections[hawser].stiffness, values: [934, 1868, 2802, 3736]}                # N/m
  amplitude: {path: bodies[fpso].loads[0].harmonic.amplitude[0], values: [5.0e4, 1.0e5, 1.5e5, 2.0e5]}  # N
  mean_load: {path: bodies[shuttle].loads[0].constant[0], values: [-2.5e4, -5.0e4, -7.5e4, -1.0e5]}     # N
