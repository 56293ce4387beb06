floatsweep: 1
# A lazy-wave riser studied on its own: a 0.3 m steel pipe from the sea floor at 300 m depth,
# 150 m of it clad in buoyancy modules (the floats' net lift, -1,500 N/m, as a segment), hung
# from a top moved 3 m in surge and 1 m in heave with a 12 s period (ramped in over 20 s).
# Records the end tensions, the shape and the moment of the flex joint at the top.
#   floatsweep static campaigns/examples/lazy-wave-riser.yaml
#   floatsweep run campaigns/examples/lazy-wave-riser.yaml -o out/lazy-wave.h5
name: lazy-wave-riser
environment: {water_depth: 300}
line_types:
  - {name: pipe, diameter: 0.3, mass_per_length: 150, weight_in_water: 800, ea: 5.0e9,
     ei: 1.0e6, cd_normal: 1.0, ca_normal: 1.0}
  - {name: buoyant, diameter: 0.8, mass_per_length: 200, weight_in_water: -1500, ea: 5.0e9,
     ei: 1.0e6, cd_normal: 1.0, ca_normal: 1.0}
lines:
  - name: riser
    end_a: {anchor: [-600, 0, -300]}
    end_b:
      prescribed:
        point: [0, 0, -10]
        harmonic: {amplitude: [3, 0, 1], period: 12}
      rotational_stiffness: 2.0e6
      direction: [0.34, 0, 0.94]
    segments:
      - {type: pipe, length: 350, elements: 35}
      - {type: buoyant, length: 150, elements: 15}
      - {type: pipe, length: 300, elements: 30}
    outputs: {shape: true}
analysis: {type: dynamic, duration: 200, time_step: 0.1, ramp: 20, output_interval: 0.5}
