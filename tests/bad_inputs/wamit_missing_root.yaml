# expect: no file
# at: 9
# key: hydro[0].wamit
# a WAMIT root that does not exist
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
hydro:
  - {name: buoy, wamit: wamit/no_such_set}
bodies:
  - name: buoy
    hydro: {set: buoy, body: 1}
    mass: 1000
    displaced_volume: 0.9756
    radii_of_gyration: [1, 1, 1]
    hydrostatics: wamit
    fixed_dofs: [surge, sway, roll, pitch, yaw]
analysis: {type: static}
