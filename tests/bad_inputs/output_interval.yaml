# expect: whole multiple of the time step
# at: 34
# an output interval that is not a whole number of steps
floatsweep: 1
name: bad-input
environment:
  water_depth: 100
bodies:
  - name: fpso
    mass: 1.0e6
    radii_of_gyration: [10, 20, 20]
  - name: shuttle
    mass: 5.0e5
    radii_of_gyration: [5, 10, 10]
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: ml1
    end_a: {anchor: [300, 0, -100]}
    end_b: {body: fpso, point: [10, 0, -5]}
    segments:
      - {type: chain, length: 350, elements: 10}
connections:
  - name: hawser
    kind: spring
    a: {body: fpso, point: [-50, 0, 2]}
    b: {body: shuttle, point: [50, 0, 2]}
    stiffness: 1868
    unstretched_length: 30
analysis:
  type: dynamic
  duration: 100
  time_step: 0.1
  output_interval: 0.25
