# expect: a number below z_top = -12 (m, body axes)
# at: 17
# a Morison strip whose bottom is above its top
floatsweep: 1
name: bad-input
environment:
  water_depth: 320
  current: {heading: 0, profile: [[0, 1.0], [320, 0.1]]}
bodies:
  - name: spar
    mass: 7.466e6
    radii_of_gyration: [50, 50, 4]
    current:
      model: morison
      strips:
        - {z_top: 10.0, z_bottom: -12.0, diameter: 6.5, cd: 0.6}
        - {z_top: -12.0, z_bottom: -4.0, diameter: 6.5, cd: 0.6}
analysis: {type: static}
