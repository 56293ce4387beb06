# expect: fits in this machine's
# at: 14
# key: lines[0].segments[0].elements
# a billion elements on one segment: refused before anything is allocated
floatsweep: 1
name: bad-input
environment: {water_depth: 320}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7, weight_in_water: 698, ea: 3.84e8}
lines:
  - name: line1
    end_a: {anchor: [853.87, 0, -320]}
    end_b: {anchor: [5.2, 0, -70]}
    segments: [{type: chain, length: 902.2, elements: 1000000000}]
analysis: {type: static}
