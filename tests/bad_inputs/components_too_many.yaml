# expect: fits in this machine's
# at: 14
# key: environment.waves.components
# two billion wave components: refused before anything is allocated
floatsweep: 1
name: bad-input
environment:
  water_depth: 320
  waves:
    spectrum: jonswap
    hs: 4
    tp: 10
    heading: 0
    components: 2000000000
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7, weight_in_water: 698, ea: 3.84e8}
lines:
  - name: line1
    end_a: {anchor: [853.87, 0, -320]}
    end_b: {anchor: [5.2, 0, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
analysis: {type: dynamic, duration: 10, time_step: 0.1}
