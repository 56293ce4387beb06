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
#   and current's yaw moments about the turret vanish: 7.05 deg. The hull starts at 7 deg
#   (statics: 3 Newton iterations from there, 5 from 0 deg, docs/theory.md section 6).
# - 13 steel catenary risers (the dissertation's tables 5.4-5.6 did not survive; these are
#   representative, ../shared/docs/fpso-6000ft.md): on the turntable at a 4.0 m radius, at
#   the turret point's depth, hanging off 12 deg from the vertical, with no bending stiffness
#   (as the dissertation). For a catenary with a horizontal tangent at touchdown the hang-off
#   angle fixes the shape whatever the weight: 2,234.2 m suspended over 1,069.8 m, plus 300 m
#   on the floor: 2,534.2 m long, anchored 1,373.8 m from the turret axis (20 elements).
#   Steel 7,850 kg/m^3, E 210 GPa; contents: oil 800, water 1,025, gas 180 (250 for gas
#   injection) kg/m^3; mass and weight in water include the contents. Top tension w s / cos
#   12 deg (catenary):
#     scr_oil_16    16 in (0.4064 m) x 25.4 mm, oil,          4,147 kN  r01
#     scr_export_16 16 in x 28.6 mm, gas export,               3,377 kN  r07
#     scr_oil_12    12.75 in (0.3239 m) x 25.4 mm, oil,       3,346 kN  r03 r05 r09
#     scr_water_10  10.75 in (0.2731 m) x 22.2 mm, water inj., 2,675 kN  r04 r10
#     scr_gasinj_10 10.75 in x 25.4 mm, gas injection,         2,348 kN  r11
#     scr_gas_10    10.75 in x 19.1 mm, gas production,        1,510 kN  r02 r08 r12 r13
#     scr_gas_8     10 in (0.254 m) x 15.9 mm, gas production, 1,084 kN  r06
#   Azimuths (deg from the bow) in the gaps between the mooring groups, unsymmetric about both
#   axes; the last three chosen so that the risers' horizontal pulls nearly cancel (14 kN
#   left of 6.7 MN). Drag on the outer diameter: Cd_n 1.0, Cd_t 0.01; Ca_n 1.0.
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
     ca_tangential: 0.5, fatigue: {curve: api-2sk-studless-chain}}
  - {name: polyester, diameter: 0.1079, mass_per_length: 42.0, weight_in_water: 35.7,
     ea: 690.168e6, mbl: 6.421e6, cd_normal: 1.2, cd_tangential: 0.008, ca_normal: 1.0,
     ca_tangential: 0.0, fatigue: {curve: api-2sk-polyester}}
  - {name: scr_oil_16, diameter: 0.4064, mass_per_length: 318.11, weight_in_water: 1815.71,
     ea: 6.385e+09, cd_normal: 1.0, cd_tangential: 0.01, ca_normal: 1.0, ca_tangential: 0.0}
  - {name: scr_export_16, diameter: 0.4064, mass_per_length: 283.71, weight_in_water: 1478.34,
     ea: 7.128e+09, cd_normal: 1.0, cd_tangential: 0.01, ca_normal: 1.0, ca_tangential: 0.0}
  - {name: scr_oil_12, diameter: 0.3239, mass_per_length: 233.84, weight_in_water: 1464.98,
     ea: 5.002e+09, cd_normal: 1.0, cd_tangential: 0.01, ca_normal: 1.0, ca_tangential: 0.0}
  - {name: scr_water_10, diameter: 0.2731, mass_per_length: 179.47, weight_in_water: 1171.19,
     ea: 3.675e+09, cd_normal: 1.0, cd_tangential: 0.01, ca_normal: 1.0, ca_tangential: 0.0}
  - {name: scr_gasinj_10, diameter: 0.2731, mass_per_length: 164.86, weight_in_water: 1027.94,
     ea: 4.151e+09, cd_normal: 1.0, cd_tangential: 0.01, ca_normal: 1.0, ca_tangential: 0.0}
  - {name: scr_gas_10, diameter: 0.2731, mass_per_length: 127.44, weight_in_water: 660.98,
     ea: 3.201e+09, cd_normal: 1.0, cd_tangential: 0.01, ca_normal: 1.0, ca_tangential: 0.0}
  - {name: scr_gas_8, diameter: 0.254, mass_per_length: 100.34, weight_in_water: 474.70,
     ea: 2.498e+09, cd_normal: 1.0, cd_tangential: 0.01, ca_normal: 1.0, ca_tangential: 0.0}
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
  - name: r01  # scr_oil_16, azimuth 45 deg, top tension 4147 kN (catenary)
    end_a: {anchor: [1056.2908, 971.4408, -1828.8]}
    end_b: {body: fpso, turret: true, point: [2.8284, 2.8284, 0.0]}
    segments: [{type: scr_oil_16, length: 2534.2, elements: 20}]
  - name: r02  # scr_gas_10, azimuth 60 deg, top tension 1510 kN (catenary)
    end_a: {anchor: [771.7624, 1189.7671, -1828.8]}
    end_b: {body: fpso, turret: true, point: [2.0000, 3.4641, 0.0]}
    segments: [{type: scr_gas_10, length: 2534.2, elements: 20}]
  - name: r03  # scr_oil_12, azimuth 30 deg, top tension 3346 kN (catenary)
    end_a: {anchor: [1274.6171, 686.9124, -1828.8]}
    end_b: {body: fpso, turret: true, point: [3.4641, 2.0000, 0.0]}
    segments: [{type: scr_oil_12, length: 2534.2, elements: 20}]
  - name: r04  # scr_water_10, azimuth 120 deg, top tension 2675 kN (catenary)
    end_a: {anchor: [-602.0624, 1189.7671, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-2.0000, 3.4641, 0.0]}
    segments: [{type: scr_water_10, length: 2534.2, elements: 20}]
  - name: r05  # scr_oil_12, azimuth 140 deg, top tension 3346 kN (catenary)
    end_a: {anchor: [-967.5608, 883.0775, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-3.0642, 2.5712, 0.0]}
    segments: [{type: scr_oil_12, length: 2534.2, elements: 20}]
  - name: r06  # scr_gas_8, azimuth 105 deg, top tension 1084 kN (catenary)
    end_a: {anchor: [-270.7220, 1327.0128, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-1.0353, 3.8637, 0.0]}
    segments: [{type: scr_gas_8, length: 2534.2, elements: 20}]
  - name: r07  # scr_export_16, azimuth 225 deg, top tension 3377 kN (catenary)
    end_a: {anchor: [-886.5908, -971.4408, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-2.8284, -2.8284, 0.0]}
    segments: [{type: scr_export_16, length: 2534.2, elements: 20}]
  - name: r08  # scr_gas_10, azimuth 205 deg, top tension 1510 kN (catenary)
    end_a: {anchor: [-1160.2581, -580.6034, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-3.6252, -1.6905, 0.0]}
    segments: [{type: scr_gas_10, length: 2534.2, elements: 20}]
  - name: r09  # scr_oil_12, azimuth 245 deg, top tension 3346 kN (catenary)
    end_a: {anchor: [-495.7534, -1245.1081, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-1.6905, -3.6252, 0.0]}
    segments: [{type: scr_oil_12, length: 2534.2, elements: 20}]
  - name: r10  # scr_water_10, azimuth 300 deg, top tension 2675 kN (catenary)
    end_a: {anchor: [771.7624, -1189.7671, -1828.8]}
    end_b: {body: fpso, turret: true, point: [2.0000, -3.4641, 0.0]}
    segments: [{type: scr_water_10, length: 2534.2, elements: 20}]
  - name: r11  # scr_gasinj_10, azimuth 320 deg, top tension 2348 kN (catenary)
    end_a: {anchor: [1137.2608, -883.0775, -1828.8]}
    end_b: {body: fpso, turret: true, point: [3.0642, -2.5712, 0.0]}
    segments: [{type: scr_gasinj_10, length: 2534.2, elements: 20}]
  - name: r12  # scr_gas_10, azimuth 312.0 deg, top tension 1510 kN (catenary)
    end_a: {anchor: [1004.1182, -1020.9508, -1828.8]}
    end_b: {body: fpso, turret: true, point: [2.6765, -2.9726, 0.0]}
    segments: [{type: scr_gas_10, length: 2534.2, elements: 20}]
  - name: r13  # scr_gas_10, azimuth 197.0 deg, top tension 1510 kN (catenary)
    end_a: {anchor: [-1228.9452, -401.6675, -1828.8]}
    end_b: {body: fpso, turret: true, point: [-3.8252, -1.1695, 0.0]}
    segments: [{type: scr_gas_10, length: 2534.2, elements: 20}]
analysis: {type: dynamic, duration: 10800, time_step: 0.1, ramp: 100, output_interval: 0.5}
