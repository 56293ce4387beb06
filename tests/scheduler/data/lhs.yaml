# Latin hypercube: 16 samples of hawser stiffness, shuttle surge load and segment length.
floatsweep_campaign: 1
name: tandem-lhs
base: tandem-base.yaml
design: lhs
samples: 16
seed: 7
parameters:
  stiffness:  {path: connections[hawser].stiffness, min: 500, max: 4000}
  load:       {path: bodies[shuttle].loads[0].constant[0], min: -6.0e5, max: -1.0e5}
  length:     {path: lines[0].segments[1].length, min: 150, max: 250}
