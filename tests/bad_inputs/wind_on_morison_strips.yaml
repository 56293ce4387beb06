# expect: wind on strips is not offered
# at: 14
# Morison strips carry current loads only
floatsweep: 1
name: bad-input
environment:
  water_depth: 320
  wind: {spectrum: constant, speed: 20, heading: 0}
bodies:
  - name: spar
    mass: 7.466e6
    radii_of_gyration: [50, 50, 4]
    wind:
      model: morison
      strips:
        - {z_top: 10.0, z_bottom: -12.0, diameter: 6.5, cd: 0.6}
analysis: {type: static}
