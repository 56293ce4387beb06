# expect: no I = 4, 5, 6 at PER = 5 s, BETA = 90 deg
# at: truncated_3.3:22
# key: hydro[0].wamit
# a .3 cut three rows short of its end
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
hydro:
  - {name: buoy, wamit: wamit/truncated_3}
bodies:
  - name: buoy
    hydro: {set: buoy, body: 1}
    mass: 1000
    displaced_volume: 0.9756
    radii_of_gyration: [1, 1, 1]
    hydrostatics: wamit
    fixed_dofs: [surge, sway, roll, pitch, yaw]
analysis: {type: static}
