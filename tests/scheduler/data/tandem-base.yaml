# Base case of the campaign tests: an FPSO and a shuttle tanker in tandem, each a point
# mass moored by springs, joined by a hawser; one mooring line for nested key paths.
# The waves leave their seed to the default, so that a campaign can add it.
floatsweep: 1
name: tandem-base
environment:
  water_depth: 100
  waves:
    spectrum: jonswap
    hs: 4.0
    tp: 10.0
    heading: 180
bodies:
  - name: fpso
    mass: 2.543e8
    radii_of_gyration: [14.77, 77.47, 79.30]
    position: [0, 0, 0, 0, 0, 0]
  - name: shuttle
    mass: 1.2e8
    radii_of_gyration: [12.0, 60.0, 61.0]
    position: [-390, 0, 0, 0, 0, 0]
    loads:
      - {constant: [-5.0e4, 0, 0, 0, 0, 0]}
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: ml1
    end_a: {anchor: [300, 0, -100]}
    end_b: {body: fpso, point: [10, 0, -5]}
    segments:
      - {type: chain, length: 200, elements: 5}
      - {type: chain, length: 150, elements: 5}
connections:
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
analysis:
  type: dynamic
  duration: 100
  time_step: 0.1
