floatsweep: 1
# Benchmark of issue 12: the OC3 Hywind spar on its three FE chains, every DOF free
# (campaigns/examples/oc3-spar-moored.yaml), in the 3-hour JONSWAP storm of
# campaigns/bench/oc3-spar-storm.yaml (H_s 6 m, T_p 10 s, 100 components, seed 1): the
# coupled Newton system of the body and its lines each step, first-order wave loads with
# radiation memory on the hull, the waves' kinematics at the lines' Gauss points.
# scripts/bench_coupled.py runs it beside its parts alone (oc3-spar-storm.yaml, the spar on
# linear springs; oc3-moorings-jonswap.yaml, the lines with prescribed fairleads). Needs
# ../shared/data (the WAMIT files of the OC3 spar).
name: bench-oc3-spar-moored-storm
environment:
  water_depth: 320
  gravity: 9.80665
  waves: {spectrum: jonswap, hs: 6.0, tp: 10.0, gamma: 3.3, heading: 0,
          omega_min: 0.25, omega_max: 2.0, components: 100, seed: 1}
hydro:
  - {name: spar, wamit: ../../../shared/data/hydro/oc3_hywind_spar/spar, memory: 60}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6, cd_normal: 1.6, cd_tangential: 0.05, ca_normal: 1.0, ca_tangential: 0.0}
bodies:
  - name: spar
    hydro: {set: spar, body: 1}
    mass: 8066048
    displaced_volume: 8029.21
    cog: [0, 0, -78.0]
    inertia: [[1.892e10, 0, 0], [0, 1.892e10, 0], [0, 0, 1.8913e8]]
    hydrostatics: wamit
    stiffness: [0, 0, 0, 0, 0, 9.834e7]
    damping: {linear: [1.0e5, 1.0e5, 1.3e5, 0, 0, 1.3e7]}
lines:
  - name: line1
    end_a: {anchor: [-853.8700, 0.0000, -320]}
    end_b: {body: spar, point: [-5.2000, 0.0000, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
  - name: line2
    end_a: {anchor: [426.9350, 739.4731, -320]}
    end_b: {body: spar, point: [2.6000, 4.5033, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
  - name: line3
    end_a: {anchor: [426.9350, -739.4731, -320]}
    end_b: {body: spar, point: [2.6000, -4.5033, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
analysis: {type: dynamic, duration: 10800, time_step: 0.1, ramp: 100, output_interval: 0.5}
