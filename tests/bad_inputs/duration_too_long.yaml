# expect: the record of the results
# at: 12
# key: analysis.duration
# 10^12 s at every 0.1 s step: a record no machine holds
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
bodies:
  - {name: buoy, mass: 1000, radii_of_gyration: [1, 1, 1], stiffness: [10, 10, 10, 10, 10, 10]}
analysis:
  type: dynamic
  duration: 1.0e12
  time_step: 0.1
