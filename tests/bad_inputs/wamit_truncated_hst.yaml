# expect: first missing is I = 4, J = 3
# at: truncated_hst.hst:22
# key: hydro[0].wamit
# a .hst cut after 20 of its 36 rows
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
hydro:
  - {name: buoy, wamit: wamit/truncated_hst}
bodies:
  - name: buoy
    hydro: {set: buoy, body: 1}
    mass: 1000
    displaced_volume: 0.9756
    radii_of_gyration: [1, 1, 1]
    hydrostatics: wamit
    fixed_dofs: [surge, sway, roll, pitch, yaw]
analysis: {type: static}
