# grid.yaml with its parameters in another order and some values written differently:
# the same cases, with the same ids.
floatsweep_campaign: 1
name: tandem-sweep
base: tandem-base.yaml
design: grid
parameters:
  seed:       {path: environment.waves.seed, range: [1, 10]}
  stiffness:  {path: connections[hawser].stiffness, values: [934.0, 1.868e3, 3736]}
  heading:    {path: environment.waves.heading, values: [180, 165, 150]}
  separation:
    path: connections[1].unstretched_length
    values: [20, 30, 50]
