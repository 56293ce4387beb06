# Benchmark (scripts/bench): the OC3 Hywind spar (platform only) in a 3-hour JONSWAP storm,
# first-order wave loads with radiation memory; moorings as the linear springs of the OC3
# definition (K11 = K22 = 41,180 N/m, K33 = 11,940 N/m, the delta lines' yaw spring
# 9.834e7 N m/rad) and the definition's extra linear damping. Needs ../shared/data (the WAMIT
# files of the OC3 spar); scripts/bench skips it when they are absent.
floatsweep: 1
name: bench-oc3-spar-storm
environment:
  water_depth: 320
  waves: {spectrum: jonswap, hs: 6.0, tp: 10.0, gamma: 3.3, heading: 0,
          omega_min: 0.25, omega_max: 2.0, components: 100, seed: 1}
hydro:
  - {name: spar, wamit: ../../../shared/data/hydro/oc3_hywind_spar/spar, memory: 60}
bodies:
  - name: spar
    hydro: {set: spar, body: 1}
    mass: 7466330
    cog: [0, 0, -89.9155]
    inertia: [[4.22923e9, 0, 0], [0, 4.22923e9, 0], [0, 0, 1.6423e8]]
    hydrostatics: wamit
    stiffness: [41180, 41180, 11940, 0, 0, 9.834e7]
    damping: {linear: [1.0e5, 1.0e5, 1.3e5, 0, 0, 1.3e7]}
analysis: {type: dynamic, duration: 10800, time_step: 0.1, ramp: 100, output_interval: 0.5}
