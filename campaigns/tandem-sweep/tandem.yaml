# Base case of the tandem-sweep campaign (campaign.yaml): the quick-start's two tandem
# FPSOs reduced to point masses in surge, each moored to the ground by a linear spring,
# joined by a tension-only hawser. M1 = M2 = 2.543e8 kg; moorings 2.389e5 N/m.
# The FPSO feels a slowly varying surge force (120 s period, as from second-order wave
# drift); the shuttle a constant pull towards -x, standing in for the mean environmental
# load (the campaign sweeps it). 5 % of critical damping in surge stands in for the hulls'
# radiation and viscous damping. The hawser joins the FPSO's stern (x = -155 m) to the
# shuttle's bow (x = +155 m): 80 m apart at the initial positions.
floatsweep: 1
name: tandem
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
      - {constant: [-4.0e5, 0, 0, 0, 0, 0]}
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
  duration: 10800
  time_step: 0.5
  ramp: 240
  output_interval: 1.0
