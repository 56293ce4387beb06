# Hawser design sweep of a tandem offloading pair (README.md): hawser stiffness x hawser
# unstretched length x mean load on the shuttle = 3 x 3 x 3 = 27 cases.
floatsweep_campaign: 1
name: tandem-sweep
base: tandem.yaml
design: grid
parameters:
  stiffness:  {path: connections[hawser].stiffness, values: [934, 1868, 3736]}         # N/m
  separation: {path: connections[hawser].unstretched_length, values: [20, 30, 50]}     # m
  mean_load:  {path: bodies[shuttle].loads[0].constant[0], values: [-2.0e5, -4.0e5, -6.0e5]}  # N, surge
