floatsweep: 1
# The OC3 Hywind spar (Jonkman 2010, NREL/TP-500-47535; numbers in ../shared/docs/
# references.md) on its three FE chains, every DOF free: static equilibrium.
#   floatsweep static campaigns/examples/oc3-spar-moored.yaml
# Reads the WAMIT set ../shared/data/hydro/oc3_hywind_spar (relative to this file:
# ../../../shared/data/...); only its hydrostatics (.hst) matter in statics.
# - The body is the whole floating system (platform, tower, rotor-nacelle), so that buoyancy
#   (rho g V, V = 8,029.21 m^3) less its weight is the lines' pull: 8,066,048 kg with its cog
#   78.0 m below the still-water line, from the parts (platform 7,466,330 kg at -89.9155 m,
#   tower 249,718 kg at +43.4 m, nacelle 240,000 kg at +89.35 m, rotor 110,000 kg at +90 m).
#   Roll and pitch inertia about that cog are approximate (the platform's 4.22923e9 kg m^2
#   moved to it, the tower as a uniform 77.6 m rod, the rotor-nacelle as points). Yaw about
#   the centreline, 1.8913e8 kg m^2: the platform's 1.6423e8 and the NREL 5-MW turbine's
#   (Jonkman et al. 2009, NREL/TP-500-38060): the rotor about a diameter, half its polar
#   3 x 11,776,047 (blades) = 1.766e7; the nacelle's yaw inertia 2.608e6; hub 56,780 kg and
#   blades 3 x 17,740 kg at the 5.0191 m overhang, 1.43e6 and 1.34e6; the tower as a thin tube
#   of 2.6 m mean radius, 1.7e6 (approximate). Statics do not use them; the surge, heave,
#   pitch and yaw decays come within 1.5 % of the report (tests/engine/coupled_oc3_test.cpp).
# Run an offset test or a decay by replacing the analysis, e.g.
#   analysis: {type: offset, body: spar, dof: surge, offsets: [0, 5, 10, 20]}
#   analysis: {type: decay, body: spar, dof: surge, offset: 10, duration: 1000, time_step: 0.1}
# - Hydrostatics from the .hst (C33 = 332,941 N/m; C44 = C55 = -4.999e9 N m/rad, buoyancy
#   only: the weight's -m g z_G comes from the cog); the delta lines' yaw spring
#   9.834e7 N m/rad and the definition's extra linear damping.
# - Three 902.2 m chains, 120 degrees apart, line 1 along -x: anchors at a radius of 853.87 m
#   on the floor at 320 m, fairleads at a radius of 5.2 m and 70 m depth. MAP++: fairlead
#   tension 911,089 N, H 736,939 N, V 535,728 N; 134.8 m on the floor.
name: oc3-spar-moored
environment: {water_depth: 320, gravity: 9.80665}
hydro:
  - {name: spar, wamit: ../../../shared/data/hydro/oc3_hywind_spar/spar, memory: 60}
line_types:
  - {name: chain, diameter: 0.09, mass_per_length: 77.7066, weight_in_water: 698.094,
     ea: 384.243e6, cd_normal: 1.6, cd_tangential: 0.1, ca_normal: 1.0, ca_tangential: 0.0}
bodies:
  - name: spar
    hydro: {set: spar, body: 1}
    mass: 8066048
    displaced_volume: 8029.21
    cog: [0, 0, -78.0]
    inertia: [[1.892e10, 0, 0], [0, 1.892e10, 0], [0, 0, 1.8913e8]]
    hydrostatics: wamit
    stiffness: [0, 0, 0, 0, 0, 9.834e7]
    damping: {linear: [1.0e5, 1.0e5, 1.3e5, 0, 0, 1.3e7]}
lines:
  - name: line1
    end_a: {anchor: [-853.8700, 0.0000, -320]}
    end_b: {body: spar, point: [-5.2000, 0.0000, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
  - name: line2
    end_a: {anchor: [426.9350, 739.4731, -320]}
    end_b: {body: spar, point: [2.6000, 4.5033, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
  - name: line3
    end_a: {anchor: [426.9350, -739.4731, -320]}
    end_b: {body: spar, point: [2.6000, -4.5033, -70]}
    segments: [{type: chain, length: 902.2, elements: 20}]
analysis: {type: static}
