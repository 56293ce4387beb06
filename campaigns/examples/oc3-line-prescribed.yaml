floatsweep: 1
# One OC3 Hywind mooring line (Jonkman 2010) studied on its own: the anchor fixed, the
# fairlead moved 5 m in surge with a 100 s period (ramped in over the first 100 s), in a
# 0.5 m/s current along the line. Records the end tensions, two node tensions, the
# utilisation against the chain's MBL, and the line shape at every output step.
#   floatsweep run campaigns/examples/oc3-line-prescribed.yaml -o out/oc3-line.h5
name: oc3-line-prescribed
environment:
  water_depth: 320
  current: {heading: 0, profile: [[0, 0.5], [320, 0.2]]}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6, mbl: 6.0e6, cd_normal: 1.6, cd_tangential: 0.1, ca_normal: 1.0,
     ca_tangential: 0.0}
lines:
  - name: line1
    end_a: {anchor: [853.87, 0, -320]}
    end_b:
      prescribed:
        point: [5.2, 0, -70]
        harmonic: {amplitude: [5.0, 0, 0], period: 100}
    segments: [{type: chain, length: 902.2, elements: 20}]
    outputs: {nodes: [0, 3, 20], shape: true}
analysis: {type: dynamic, duration: 400, time_step: 0.1, ramp: 100, output_interval: 0.5}
