# expect: without rotational_stiffness
# at: 11
# a direction on a pinned end means nothing: refused, not ignored
floatsweep: 1
name: bad-input
environment: {water_depth: 320}
line_types:
  - {name: riser, diameter: 0.3, mass_per_length: 150, ea: 3.0e9, ei: 2.0e7}
lines:
  - name: r1
    end_a: {anchor: [-400, 0, -320], direction: [1, 0, 0]}
    end_b: {anchor: [0, 0, -20]}
    segments: [{type: riser, length: 520, elements: 10}]
analysis: {type: static}
