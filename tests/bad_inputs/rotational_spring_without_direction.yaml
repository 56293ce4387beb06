# expect: the end's clamped tangent direction
# at: 13
# a rotational end spring needs the direction it holds the tangent to
floatsweep: 1
name: bad-input
environment: {water_depth: 320}
line_types:
  - {name: riser, diameter: 0.3, mass_per_length: 150, ea: 3.0e9, ei: 2.0e7}
lines:
  - name: r1
    end_a: {anchor: [-400, 0, -320]}
    end_b:
      anchor: [0, 0, -20]
      rotational_stiffness: 1.0e6
    segments: [{type: riser, length: 520, elements: 10}]
analysis: {type: static}
