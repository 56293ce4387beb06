floatsweep: 1
# Benchmark of issue 12 (item 6): campaigns/bench/oc3-moorings.yaml, the OC3 Hywind mooring
# system with its three fairleads prescribed to move 5 m in surge at a 100 s period, in the
# JONSWAP sea of the spar storm (campaigns/bench/oc3-spar-storm.yaml: H_s 6 m, T_p 10 s,
# gamma 3.3, 100 components from 0.25 to 2 rad/s, heading 0, seed 1), waves ramped in with the
# fairlead motion over the first 100 s; the lines' Morison loads take the waves' Wheeler-
# stretched kinematics at their Gauss points. scripts/bench_lines.py runs it beside the calm
# case: lines in waves should cost no more than 1.5 times the same lines in calm water.
name: oc3-moorings-jonswap
environment:
  water_depth: 320
  gravity: 9.80665
  waves: {spectrum: jonswap, hs: 6.0, tp: 10.0, gamma: 3.3, heading: 0,
          omega_min: 0.25, omega_max: 2.0, components: 100, seed: 1}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6, cd_normal: 1.6, cd_tangential: 0.1, ca_normal: 1.0, ca_tangential: 0.0}
lines:
  - name: line1
    end_a: {anchor: [-853.8700, 0.0000, -320]}
    end_b:
      prescribed:
        point: [-5.2000, 0.0000, -70]
        harmonic: {amplitude: [5.0, 0, 0], period: 100}
    segments: [{type: chain, length: 902.2, elements: 20}]
  - name: line2
    end_a: {anchor: [426.9350, 739.4731, -320]}
    end_b:
      prescribed:
        point: [2.6000, 4.5033, -70]
        harmonic: {amplitude: [5.0, 0, 0], period: 100}
    segments: [{type: chain, length: 902.2, elements: 20}]
  - name: line3
    end_a: {anchor: [426.9350, -739.4731, -320]}
    end_b:
      prescribed:
        point: [2.6000, -4.5033, -70]
        harmonic: {amplitude: [5.0, 0, 0], period: 100}
    segments: [{type: chain, length: 902.2, elements: 20}]
analysis: {type: dynamic, duration: 3600, time_step: 0.1, ramp: 100, output_interval: 0.1}
