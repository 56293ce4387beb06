# expect: found an empty file
# at: empty_hst.hst:1
# key: hydro[0].wamit
# an empty .hst beside a valid .1
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
hydro:
  - {name: buoy, wamit: wamit/empty_hst}
bodies:
  - name: buoy
    hydro: {set: buoy, body: 1}
    mass: 1000
    displaced_volume: 0.9756
    radii_of_gyration: [1, 1, 1]
    hydrostatics: wamit
    fixed_dofs: [surge, sway, roll, pitch, yaw]
analysis: {type: static}
