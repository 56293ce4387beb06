floatsweep: 1
# Benchmark of issue 4: the OC3 Hywind mooring system (Jonkman 2010; ../shared/docs/
# references.md): three 902.2 m chains from anchors at a radius of 853.87 m and 320 m depth
# to fairleads at 5.2 m and 70 m depth, line 1 along -x (downwind of the hull), 120 degrees
# apart. All three fairleads move together 5 m in surge with a 100 s period, ramped in over
# the first 100 s, for one simulated hour at dt = 0.1 s. Line hydrodynamics as MoorDyn's OC3
# test input (Cd normal 1.6, axial 0.1 on the same law 1/2 rho pi d Cd_t |v_t| v_t, Ca normal 1,
# axial 0). scripts/bench_lines.py runs it with 5, 10, 20, 40 and 80 elements per line.
name: oc3-moorings
environment:
  water_depth: 320
  gravity: 9.80665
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
