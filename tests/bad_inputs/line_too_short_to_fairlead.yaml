# expect: 205.035 m too short
# at: 18
# key: lines[0].segments
# a line 300 m long (303 m at its MBL) from an anchor sqrt(500^2 + 90^2) = 508.035 m from
# its body's fairlead: 205.035 m too short
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
bodies:
  - {name: buoy, mass: 1.0e5, radii_of_gyration: [5, 5, 5], stiffness: [0, 0, 1.0e6, 1.0e7, 1.0e7, 0]}
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8, mbl: 1.0e6}
lines:
  - name: ml1
    end_a: {anchor: [-500, 0, -100]}
    end_b: {body: buoy, point: [0, 0, -10]}
    segments:
      - {type: chain, length: 300, elements: 10}
analysis: {type: static}
