# expect: a line type with bending stiffness (ei > 0) at this end
# at: 14
# a rotational end spring on a chain, which has no bending stiffness to carry its moment
floatsweep: 1
name: bad-input
environment: {water_depth: 320}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7, ea: 3.84e8}
lines:
  - name: l1
    end_a: {anchor: [-853.87, 0, -320]}
    end_b:
      anchor: [-5.2, 0, -70]
      rotational_stiffness: 1.0e6
      direction: [0.5, 0, 1]
    segments: [{type: chain, length: 902.2, elements: 10}]
analysis: {type: static}
