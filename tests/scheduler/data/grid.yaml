# The contract's example: 3 headings x 3 separations x 3 stiffnesses x 10 seeds = 270.
floatsweep_campaign: 1
name: tandem-sweep
base: tandem-base.yaml
design: grid
parameters:
  heading:    {path: environment.waves.heading, values: [150, 165, 180]}
  separation: {path: connections[hawser].unstretched_length, values: [20, 30, 50]}
  stiffness:  {path: connections[hawser].stiffness, values: [934, 1868, 3736]}
  seed:       {path: environment.waves.seed, range: [1, 10]}
