# Base case of the campaign benchmark (campaign.yaml): the quick-start two-mass-spring
# model of campaigns/quickstart/two-mass-spring.yaml, 20 simulated minutes at dt = 0.1 s
# (about 0.4 s of wall time), written every second.
floatsweep: 1
name: bench-campaign-64
environment:
  water_depth: 1828.8
bodies:
  - name: fpso
    mass: 2.543e8
    radii_of_gyration: [14.77, 77.47, 79.30]
    position: [0, 0, 0, 0, 0, 0]
    fixed_dofs: [sway, heave, roll, pitch, yaw]
    damping:
      linear: [7.8e5, 0, 0, 0, 0, 0]
    loads:
      - {harmonic: {amplitude: [1.0e5, 0, 0, 0, 0, 0], period: 120.0, phase: 0.0}}
  - name: shuttle
    mass: 2.543e8
    radii_of_gyration: [14.77, 77.47, 79.30]
    position: [-390, 0, 0, 0, 0, 0]
    fixed_dofs: [sway, heave, roll, pitch, yaw]
    damping:
      linear: [7.8e5, 0, 0, 0, 0, 0]
    loads:
      - {constant: [-5.0e4, 0, 0, 0, 0, 0]}
connections:
  - name: mooring-fpso
    kind: spring
    a: {body: fpso, point: [0, 0, 0]}
    b: {anchor: [1000, 0, 0]}
    stiffness: 2.389e5
    unstretched_length: 1000
    tension_only: false
  - name: mooring-shuttle
    kind: spring
    a: {body: shuttle, point: [0, 0, 0]}
    b: {anchor: [-1390, 0, 0]}
    stiffness: 2.389e5
    unstretched_length: 1000
    tension_only: false
  - name: hawser
    kind: spring
    a: {body: fpso, point: [-155, 0, 2]}
    b: {body: shuttle, point: [155, 0, 2]}
    stiffness: 1868.0
    unstretched_length: 30.0
    tension_only: true
analysis:
  type: dynamic
  duration: 1200
  time_step: 0.1
  ramp: 120
  output_interval: 1.0
