# Quick-start campaign (./scripts/demo): the two-mass-spring tandem of two-mass-spring.yaml
# with the hawser stiffness halved and doubled, and the FPSO's slowly varying load at two
# periods: 6 cases of 3 simulated hours each.
floatsweep_campaign: 1
name: quickstart
base: two-mass-spring.yaml
design: grid
parameters:
  hawser_stiffness: {path: "connections[hawser].stiffness", values: [934, 1868, 3736]}
  load_period: {path: "bodies[fpso].loads[0].harmonic.period", values: [100, 120]}
