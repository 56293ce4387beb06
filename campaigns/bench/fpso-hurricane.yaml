floatsweep: 1
# Benchmark (scripts/bench): the turret FPSO of campaigns/examples/fpso-turret.yaml (every
# number of the hull, turret and lines is documented there) in the dissertation's 100-year
# Gulf of Mexico hurricane (its table 8.3), 3 hours, dt 0.1 s, 20 elements per line.
# - Headings are directions of travel, counter-clockwise from +x (the bow, East): the waves
#   travel along -x (head seas, 180 deg), the wind at 210 deg and the current at 150 deg, the
#   dissertation's non-parallel directions.
# - Waves: JONSWAP H_s 12.19 m, T_p 14 s, gamma 2.5; 100 components over 0.3-1.6 rad/s (the
#   dissertation's 0.5-1.2 rad/s widened to hold the spectrum's tails). The hull has no wave
#   loads: without panel data there is no first-order excitation and no mean drift (the
#   engine's drift models need WAMIT quadratic transfer functions); the waves act on the lines.
# - Wind: API RP 2A spectrum, 41.12 m/s at 10 m taken as the 1-hour mean the engine asks for
#   (the dissertation's chapter VIII calls it a 1-minute mean: API's gust factor would make
#   the hour's mean 34.6 m/s); hull coefficients in fpso-wind.csv on the tabulated areas,
#   frontal 1,012 m^2 and transverse 3,772 m^2, at 15 m above the water line (assumed).
# - Current: 1.0668 m/s from the surface to 60.96 m, linear to 0.0914 m/s at 91.44 m, then
#   0.0914 m/s to the floor; hull coefficients in fpso-current.csv on L_pp T, at half draft.
# - Yaw free: the hull weathervanes about its turret; the static heading is where the wind's
#   and current's yaw moments about the turret vanish.
name: bench-fpso-hurricane
environment:
  water_depth: 1828.8
  water_density: 1025
  gravity: 9.80665
  waves: {spectrum: jonswap, hs: 12.19, tp: 14.0, gamma: 2.5, heading: 180,
          omega_min: 0.3, omega_max: 1.6, components: 100, seed: 1}
  wind: {spectrum: api, speed: 41.12, reference_height: 10, heading: 210, seed: 1}
  current:
    heading: 150
    profile: [[0, 1.0668], [60.96, 1.0668], [91.44, 0.0914], [1828.8, 0.0914]]
line_types:
  - {name: chain, diameter: 0.0889, mass_per_length: 164.9, weight_in_water: 1406.27,
     ea: 794.841e6, mbl: 6.515e6, cd_normal: 2.4, cd_tangential: 1.15, ca_normal: 1.0,
     ca_tangential: 0.5}
  - {name: polyester, diameter: 0.1079, mass_per_length: 42.0, weight_in_water: 35.7,
     ea: 690.168e6, mbl: 6.421e6, cd_normal: 1.2, cd_tangential: 0.008, ca_normal: 1.0,
     ca_tangential: 0.0}
bodies:
  - name: fpso
    mass: 240.869e6
    position: [0, 0, 0, 0, 0, 7]
    cog: [0, 0, -4.77]
    radii_of_gyration: [14.77, 77.47, 79.30]
    hydrostatics: [0, 0, 1.34694e8, 2.38574e9, 9.42627e11, 0]
    added_mass: [1.2e7, 2.02e8, 2.54e8, 1.05e10, 2.04e12, 1.11e12]
    damping:
      linear: [0, 0, 2.6e7, 2.9e9, 1.8e11, 0]
      quadratic: [4.4e4, 2.0e6, 0, 0, 0, 1.87e12]
    wind: {model: table, frontal_area: 1012, lateral_area: 3772, length: 310,
           table: fpso-wind.csv, centre: [0, 0, 15]}
    current: {model: table, length: 310, draft: 18.09, table: fpso-current.csv,
              centre: [0, 0, -9.05]}
    turret: {point: [84.85, 0, -19.61], inertia_zz: 6.3e7}
lines:
  - name: e1
    end_a: {anchor: [752.3004, -58.3943, -1828.8]}
    end_b: {body: fpso, turret: true, point: [6.9734, -0.6101, 0.0]}
    segments: &segments
      - {type: chain, length: 914.4, elements: 8}
      - {type: polyester, length: 1127.8, elements: 10}
      - {type: chain, length: 45.7, elements: 2}
  - name: e2
    end_a: {anchor: [754.8500, 0.0, -1828.8]}
    end_b: {body: fpso, turret: true, point: [7.0000, 0.0, 0.0]}
    segments: *segments
  - name: e3
    end_a: {anchor: [752.3004, 58.3943, -1828.8]}
    end_b: {body: fpso, turret: true, point: [6.9734, 0.6101, 0.0]}
    segments: *segments
  - name: n1
    end_a: {anchor: [143.2443, 667.4504, -1828.8]}
    end_b: {body: fpso, turret: true, point: [0.6101, 6.9734, 0.0]}
    segments: *segments
  - name: n2
    end_a: {anchor: [84.8500, 670.0000, -1828.8]}
    end_b: {body: fpso, turret: true, point: [0.0, 7.0000, 0.0]}
    segments: *segments
  - name: n3
    end_a: {anchor: [26.4557, 667.4504, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-0.6101, 6.9734, 0.0]}
    segments: *segments
  - name: w1
    end_a: {anchor: [-582.6004, 58.3943, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-6.9734, 0.6101, 0.0]}
    segments: *segments
  - name: w2
    end_a: {anchor: [-585.1500, 0.0, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-7.0000, 0.0, 0.0]}
    segments: *segments
  - name: w3
    end_a: {anchor: [-582.6004, -58.3943, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-6.9734, -0.6101, 0.0]}
    segments: *segments
  - name: s1
    end_a: {anchor: [26.4557, -667.4504, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-0.6101, -6.9734, 0.0]}
    segments: *segments
  - name: s2
    end_a: {anchor: [84.8500, -670.0000, -1828.8]}
    end_b: {body: fpso, turret: true, point: [0.0, -7.0000, 0.0]}
    segments: *segments
  - name: s3
    end_a: {anchor: [143.2443, -667.4504, -1828.8]}
    end_b: {body: fpso, turret: true, point: [0.6101, -6.9734, 0.0]}
    segments: *segments
analysis: {type: dynamic, duration: 10800, time_step: 0.1, ramp: 100, output_interval: 0.5}
