floatsweep: 1
# The turret-moored FPSO in 6,000 ft of water (the dissertation's chapter V; design data in
# the dissertation's tables 5.1 and 5.2): static equilibrium in calm water.
#   floatsweep static campaigns/examples/fpso-turret.yaml
# Self-contained: no WAMIT data, no CSV. Replace the analysis for an offset test or a decay:
#   analysis: {type: offset, body: fpso, dof: surge, offsets: [0, 10, 20, 40]}
#   analysis: {type: decay, body: fpso, dof: roll, offset: 5, duration: 200, time_step: 0.1}
#   analysis: {type: decay, body: fpso, dof: surge, offset: 20, duration: 3000, time_step: 0.5}
# The 3-hour 100-year hurricane is campaigns/bench/fpso-hurricane.yaml. Checked by
# tests/engine/fpso_turret_test.cpp (docs/validation.md, "The turret FPSO").
#
# Axes: x forward (the bow points East, +x), z up. The reference point is on the still-water
# line, on the centre line, at the centre of buoyancy (6.6 m forward of midship); the cog is
# there too (even keel) at KG - T = 13.32 - 18.09 = -4.77 m.
# - Mass 240,869 t (the displacement; buoyancy = weight, no displaced_volume); radii of
#   gyration in air 14.77 / 77.47 / 79.30 m about the cog.
# - Hydrostatics in the engine's convention (docs/theory.md section 3: buoyancy's restoring in
#   the matrix, the weight's -m g z_G from the weight at the cog, as a WAMIT .hst):
#   C33 = rho g A_wp = 1025 * 9.80665 * 13,400 = 1.34694e8 N/m,
#   C44 = Delta g (GM_t + z_G) = 2.36212e9 N * (5.78 - 4.77) m = 2.38574e9 N m/rad,
#   C55 = Delta g (GM_l + z_G) = 2.36212e9 N * (403.83 - 4.77) m = 9.42627e11 N m/rad,
#   so that with the weight's term the totals are Delta g GM_t = 1.36530e10 and
#   Delta g GM_l = 9.53894e11 N m/rad. The centre of flotation (1.0 m forward of midship, 5.6 m
#   aft of the reference point) is taken at the reference point: its heave-pitch coupling
#   C35 = -rho g A_wp x_f = 7.5e8 N and the 0.4 % of C55 it would add (rho g A_wp x_f^2) are
#   left out.
# - Added mass, constant, no panel data yet (docs/validation.md gives the working):
#   A11 = 1.2e7 kg: assumed 5 % of the mass (a usual first estimate for a full-form hull);
#   A22 = 2.02e8 kg and A66 = 1.11e12 kg m^2: Clarke, Gedling and Hine (1983, Trans. RINA 125),
#     -Y'_vdot = pi (T/L)^2 [1 + 0.16 C_B B/T - 5.1 (B/L)^2] on rho L^3 / 2,
#     -N'_rdot = pi (T/L)^2 [1/12 + 0.017 C_B B/T - 0.33 B/L] on rho L^5 / 2;
#   A33 = 2.54e8 kg: strip theory with the 2-D section value rho pi B^2 / 8 per metre over
#     L C_wp (310 m * 0.9164);
#   A55 = 2.04e12 kg m^2: the same strips' A33 L^2 / 12;
#   A44 = 1.05e10 kg m^2: assumed 20 % of the hull's roll inertia about its cog.
# - Damping (body axes): linear 5 % of critical in heave, roll and pitch (a stand-in for the
#   wave radiation damping a panel method would give: 2.6e7 N s/m, 2.9e9 and 1.8e11 N m s/rad),
#   none in surge, sway and yaw (the lines' drag damps the slow motions); quadratic cross-flow
#   drag rho Cd / 2 on the underwater hull, Cd 0.1 along it (B T: 4.4e4 N s^2/m^2), 0.7 across
#   it (L T: 2.0e6 N s^2/m^2; yaw T L^4 / 32: 1.87e12 N m s^2/rad^2).
# - Turret on the centre line 63.55 m aft of the forward perpendicular (155 m forward of
#   midship): x = 155 - 63.55 - 6.6 = 84.85 m; 1.52 m below the base: z = -(18.09 + 1.52)
#   = -19.61 m. Turntable yaw inertia 6.3e7 kg m^2 (assumed: 2,000 t at a 5.6 m radius of
#   gyration, the 15.85 m turret); a free bearing (no friction, no damping).
# - Yaw: the turret hull has no static heading in calm water (docs/theory.md section 5b), so
#   its yaw is held; the turntable's yaw is free (the lines' moment about the turret holds it).
# - 12 lines in 4 groups of 3, 5 degrees apart, group centres E, N, W, S; stoppers on a
#   7.0 m radius on the turntable at the turret point's depth. Each, anchor to fairlead:
#   chain 914.4 m, polyester 1,127.8 m, chain 45.7 m. Chain: 88.9 mm, 164.9 kg/m in air,
#   143.4 kg/m in water = 143.4 * 9.80665 = 1,406.27 N/m, EA 794,841 kN, MBL 6,515 kN.
#   Polyester: 107.9 mm, 42.0 kg/m, EA 690,168 kN, MBL 6,421 kN; its tabulated "weight in
#   water 35.7 kg/m" is read as 35.7 N/m: at 35.7 kg/m (350 N/m) a line hanging straight down
#   would need at least 1.35 MN at the top, above the 1,201 kN pretension; 35.7 N/m is the
#   only reading that reaches it.
#   Drag and added mass on the nominal diameter: studless chain Cd_n 2.4, Cd_t 1.15
#   (DNV-OS-E301), Ca_n 1.0, Ca_t 0.5; polyester rope Cd_n 1.2, Cd_t 0.008 (DNV-OS-E301),
#   Ca_n 1.0, Ca_t 0.
#   Fatigue (floatsweep post fatigue): API RP 2SK T-N curves for studless chain (grade K4,
#   the table's) and polyester rope, each referred to its MBL.
# - Anchor radius 670.0 m from the turret centre (663.0 m horizontally from each fairlead,
#   which is 1,809.2 m above the floor): the elastic catenary with the floor gives the
#   1,201 kN pretension there (145 m of chain on the floor); the FE statics give it within
#   1 % (tests/engine/fpso_turret_test.cpp).
# - Elements per line: 8 (anchor chain), 10 (polyester), 2 (top chain).
# - Risers: the 13 steel catenary risers are in campaigns/bench/fpso-hurricane.yaml only, so
#   that the line pattern here stays symmetric (docs/validation.md).
name: fpso-turret
environment: {water_depth: 1828.8, water_density: 1025, gravity: 9.80665}
line_types:
  - {name: chain, diameter: 0.0889, mass_per_length: 164.9, weight_in_water: 1406.27,
     ea: 794.841e6, mbl: 6.515e6, cd_normal: 2.4, cd_tangential: 1.15, ca_normal: 1.0,
     ca_tangential: 0.5, fatigue: {curve: api-2sk-studless-chain}}
  - {name: polyester, diameter: 0.1079, mass_per_length: 42.0, weight_in_water: 35.7,
     ea: 690.168e6, mbl: 6.421e6, cd_normal: 1.2, cd_tangential: 0.008, ca_normal: 1.0,
     ca_tangential: 0.0, fatigue: {curve: api-2sk-polyester}}
bodies:
  - name: fpso
    mass: 240.869e6
    cog: [0, 0, -4.77]
    radii_of_gyration: [14.77, 77.47, 79.30]
    hydrostatics: [0, 0, 1.34694e8, 2.38574e9, 9.42627e11, 0]
    added_mass: [1.2e7, 2.02e8, 2.54e8, 1.05e10, 2.04e12, 1.11e12]
    damping:
      linear: [0, 0, 2.6e7, 2.9e9, 1.8e11, 0]
      quadratic: [4.4e4, 2.0e6, 0, 0, 0, 1.87e12]
    fixed_dofs: [yaw]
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
analysis: {type: static}
