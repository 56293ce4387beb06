# The contract's example (shared/docs/case-format.md), completed so that every name it
# uses exists: the shuttle body, the polyester line type, and the lengths the hull tables
# need (length for a wind table with a yaw moment; length and draft for a current table).
floatsweep: 1                  # format version
name: fpso-shuttle-tandem
environment:
  water_depth: 1828.8
  water_density: 1025.0
  air_density: 1.225
  gravity: 9.80665
  waves:
    spectrum: jonswap
    hs: 12.19
    tp: 14.0
    gamma: 2.5
    normalisation: exact
    heading: 180
    omega_min: 0.2
    omega_max: 1.2
    components: 100
    seed: 1
  wind:
    spectrum: api
    speed: 41.12
    reference_height: 10
    heading: 210
    seed: 2
  seabed:
    stiffness: 3.0e6
    damping: 3.0e5
    friction: 0.0
  current:
    heading: 150
    profile:
      - [0.0, 1.0668]
      - [60.96, 1.0668]
      - [91.44, 0.0914]
      - [1828.8, 0.0914]

hydro:
  - name: tandem
    wamit: hydro/tandem
    length_scale: 1.0

bodies:
  - name: fpso
    hydro: {set: tandem, body: 1}
    mass: 2.397e8
    cog: [0.0, 0.0, -4.77]
    radii_of_gyration: [14.77, 77.47, 79.30]
    position: [0, 0, 0, 0, 0, 0]
    hydrostatics: wamit
    displaced_volume: 8029.2
    damping:
      linear: [0, 0, 0, 0, 0, 0]
      quadratic: [0, 0, 0, 0, 0, 0]
    wind:
      model: table
      frontal_area: 1012
      lateral_area: 3772
      length: 310
      table: coeffs/fpso-wind.csv
    current:
      model: table
      length: 310
      draft: 20.6
      table: coeffs/fpso-current.csv
    fixed_dofs: []
    added_mass: [0, 0, 0, 0, 0, 0]
    stiffness: [0, 0, 0, 0, 0, 98340000]
    loads:
      - {constant: [0, 0, 0, 0, 0, 0]}
      - {harmonic: {amplitude: [1.0e5, 0, 0, 0, 0, 0], period: 100.0, phase: 0.0}}
      - {time_series: loads/fpso.csv}
  - name: shuttle
    hydro: {set: tandem, body: 2}
    mass: 1.2e8
    inertia: [[1.0e10, 0, 0], [0, 5.0e11, 0], [0, 0, 5.2e11]]
    position: [-340, 0, 0, 0, 0, 180]
    hydrostatics: [0, 0, 6.0e7, 2.0e9, 1.5e11, 0]
    wind: {model: coefficient, cw: 2671.6, centre: [0, 0, 20]}
    fixed_dofs: [heave, roll, pitch]

line_types:
  - name: chain
    diameter: 0.0889
    mass_per_length: 164.9
    weight_in_water: 1406.8
    ea: 7.94841e8
    ei: 0.0
    cd_normal: 2.4
    cd_tangential: 0.4
    ca_normal: 1.0
    ca_tangential: 0.0
    mbl: 6.515e6
  - name: polyester
    diameter: 0.2
    mass_per_length: 30.0
    ea: 1.5e8

lines:
  - name: ml1
    end_a: {anchor: [1905.0, 0.0, -1828.8]}
    end_b: {body: fpso, point: [116.27, 7.0, -20.6]}
    segments:
      - {type: chain, length: 914.4, elements: 10}
      - {type: polyester, length: 1127.8, elements: 20}
      - {type: chain, length: 45.7, elements: 2}
  - name: studied-alone
    end_a: {anchor: [853.87, 0.0, -320.0]}
    end_b:
      prescribed:
        point: [5.2, 0.0, -70.0]
        harmonic: {amplitude: [5.0, 0.0, 0.0], period: 100.0, phase: 30.0}
    segments:
      - {type: chain, length: 902.2, elements: 20}
  - name: moved-by-file
    end_a: {anchor: [853.87, 100.0, -320.0]}
    end_b:
      prescribed:
        point: [5.2, 100.0, -70.0]
        time_series: motion/fairlead.csv
    segments:
      - {type: chain, length: 902.2, elements: 20}

connections:
  - name: hawser
    kind: spring
    a: {body: fpso, point: [-155.0, 0.0, 2.0]}
    b: {body: shuttle, point: [155.0, 0.0, 2.0]}
    stiffness: 1868.0
    unstretched_length: 30.0
    tension_only: true
    damping: 0.0
  - name: mooring-dolphin
    a: {body: shuttle, point: [0.0, 0.0, 0.0]}
    b: {anchor: [-600.0, 0.0, 5.0]}
    stiffness: 1.0e4
    unstretched_length: 250.0
    tension_only: false

added_mass_coupling:
  - {a: fpso, b: shuttle, matrix: [1.0e6, 2.0e6, 0, 0, 0, 0]}

analysis:
  type: dynamic
  duration: 10800
  time_step: 0.1
  ramp: 100
  output_interval: 0.5
  interaction: combined
  wave_drift: newman
  integrator: {rho_infinity: 0.8}
  newton: {tolerance: 1.0e-9, max_iterations: 30}
