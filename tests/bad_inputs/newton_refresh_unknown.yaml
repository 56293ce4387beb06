# expect: one of: per_line, whole
# at: 16
# a Newton matrix refresh that is neither per_line nor whole
floatsweep: 1
name: bad-input
environment: {water_depth: 100}
line_types:
  - {name: chain, diameter: 0.1, mass_per_length: 100, ea: 1.0e8}
lines:
  - name: ml1
    end_a: {anchor: [300, 0, -100]}
    end_b: {prescribed: {point: [10, 0, -5], harmonic: {amplitude: [1, 0, 0], period: 10}}}
    segments: [{type: chain, length: 350, elements: 10}]
analysis:
  type: dynamic
  newton: {refresh: sometimes}
  duration: 10
  time_step: 0.1
