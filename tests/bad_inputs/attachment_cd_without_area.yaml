# expect: expected key 'area'
# at: 14
# an attachment's drag coefficient without the area it acts on
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: ml1
    end_a: {anchor: [-150, 0, -100]}
    end_b: {anchor: [150, 0, -20]}
    segments: [{type: chain, length: 350, elements: 10}]
    attachments: [{node: 5, mass: 2000, weight_in_water: 1.0e4, cd: 1.2}]
analysis: {type: static}
