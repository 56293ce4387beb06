# expect: a line that weighs more than its buoyancy
# at: 11
# a line whose buoyant segment outweighs the rest: it would float away
floatsweep: 1
name: bad-input
environment: {water_depth: 300}
line_types:
  - {name: pipe, diameter: 0.3, mass_per_length: 150, weight_in_water: 800, ea: 5.0e9}
  - {name: buoyant, diameter: 0.8, mass_per_length: 200, weight_in_water: -1500, ea: 5.0e9}
lines:
  - name: riser
    end_a: {anchor: [-600, 0, -300]}
    end_b: {anchor: [0, 0, -10]}
    segments:
      - {type: pipe, length: 200, elements: 20}
      - {type: buoyant, length: 400, elements: 10}
      - {type: pipe, length: 200, elements: 20}
analysis: {type: static}
