# lhs.yaml with its parameters in another order: the same samples.
floatsweep_campaign: 1
name: tandem-lhs
base: tandem-base.yaml
design: lhs
samples: 16
seed: 7
parameters:
  length:     {path: lines[0].segments[1].length, min: 150, max: 250}
  load:       {path: bodies[shuttle].loads[0].constant[0], min: -6.0e5, max: -1.0e5}
  stiffness:  {path: connections[hawser].stiffness, min: 500, max: 4000}
