"""The LAMMPS cross-check cases (docs/crosscheck-lammps.md has the table with the measured
differences and the round-off study behind every tolerance).

Each case is a granwave input from inputs/ plus --set overrides; lammps_crosscheck.py
maps the resulting run onto lammps_granular.in. Fields are granwave /signals names, the
LAMMPS side is the per-type (= layer) mean of vx vy vz omegax omegay omegaz.

Tolerances: about ten times the larger of the measured difference and the difference
between two LAMMPS runs that differ only in round-off (the packing shifted by +0.5 m in z,
`--study`), rounded up, so that a pass means "agrees to round-off" and any modelling
difference (a one-step lag of the springs gives 1e-2, the lever arm a - delta/2 instead of
a 2e-2) fails.
"""

# Sticking friction: kt = 0.2 kn, mu = 0.5. In the regular bar the 0.01 m/s pulses load
# the springs to |f_t| < 0.02 f_n (the S wave still conserves its energy at mu = 0.02),
# i.e. below 4 % of the Coulomb limit, so nothing slides.
FRICTIONAL = ["contact.kt=2.0e4", "contact.mu_s=0.5", "contact.mu_d=0.5"]

CASES = {
    "p_wave": {
        "what": "frictionless linear P wave (gran/hooke)",
        "input": "inputs/fcc_p_wave.toml",
        "sets": [],
        "fields": ["v_z"],
        "tolerance": 3e-6,
    },
    "s_wave": {
        "what": "frictional S wave, sticking (gran/hooke/history, kt = 0.2 kn)",
        "input": "inputs/fcc_s_wave_kt02.toml",
        "sets": FRICTIONAL,
        "lever_arm": "radius",
        "fields": ["v_x", "w_y"],
        "tolerance": 3e-8,
    },
    "r_wave": {
        "what": "frictional R wave (w_z kick), sticking",
        "input": "inputs/fcc_r_wave.toml",
        # The rotational pulse is slow (it peaks at layer 100 at t = 2.3 ms): a shorter bar
        # run longer, at the cost of the 1.5 ms reference run.
        "sets": FRICTIONAL + ["packing.layers=120", "run.duration=2.5e-3"],
        "lever_arm": "radius",
        "fields": ["w_z"],
        "tolerance": 3e-12,
    },
    "s_wave_sliding": {
        "what": "frictional S wave with sliding contacts (mu = 0.01)",
        "input": "inputs/fcc_s_wave_kt02.toml",
        # mu f_n = 1e-3 N: contacts stick at mu >= 0.02 (no energy loss) and slide below;
        # at 0.01 the wave loses about 40 % of its energy by the end.
        "sets": ["contact.kt=2.0e4", "contact.mu_s=0.01", "contact.mu_d=0.01"],
        "lever_arm": "radius",
        "fields": ["v_x", "w_y"],
        "tolerance": 3e-8,
        # Proof that contacts slide: sticking contacts conserve the wave energy to 1e-4,
        # sliding ones dissipate it.
        "min_dissipation": 0.1,
    },
    "hertz_p_wave": {
        "what": "frictionless Hertz P wave (gran/hertz/history, Kn = k_H/sqrt(a/2))",
        "input": "inputs/fcc_p_wave.toml",
        "sets": ['contact.normal="hertz"', "contact.kh=4.5e7"],
        "fields": ["v_z"],
        "tolerance": 3e-6,
    },
    "dashpot_s_wave": {
        "what": "frictional S wave with normal and tangential dashpots (dampflag 1)",
        "input": "inputs/fcc_s_wave_kt02.toml",
        "sets": FRICTIONAL + ["contact.gamma_n=0.01", "contact.gamma_t=0.01"],
        "lever_arm": "radius",
        "fields": ["v_x", "w_y"],
        "tolerance": 3e-8,
    },
    "background_p_wave": {
        "what": "frictionless P wave with background damping gamma_b (fix viscous)",
        "input": "inputs/fcc_p_wave.toml",
        "sets": ["background.gamma_b=5.0e-3"],
        "fields": ["v_z"],
        "tolerance": 3e-6,
    },
    "background_rotation": {
        "what": "frictionless P wave plus a w_z kick, gamma_b and gamma_br (fix langevin, T = 0)",
        "input": "inputs/fcc_p_wave.toml",
        # Frictionless: the kicked layer's spin decays only by gamma_br, w_z = w0
        # exp(-gamma_br a^2 t/I) = w0 exp(-t/(0.3 * 1.68e-3 s)), compared at layer 1; v_z at
        # layer 10 checks the translational part. A 20-layer bar is enough for that
        # (background_p_wave covers the long bar), at a tenth of the cost.
        "sets": ["background.gamma_b=5.0e-3", "background.gamma_br=6.666666666666667e-3",
                 "source.angular_velocity=[0.0, 0.0, 10.0]", "packing.layers=20"],
        "fields": ["v_z:10", "w_z:1"],
        "tolerance": 2e-6,
    },
    "poly_p_wave": {
        "what": "relaxed polydisperse packing (Da = 2 delta), frictionless P wave",
        "input": "inputs/poly_p_wave_da2.toml",
        "sets": [],
        "packing": True,
        "fields": ["v_z"],
        "tolerance": 3e-5,
    },
    "poly_s_wave": {
        # Not all sticking: contacts with small overlaps slide or open (the wave loses
        # 18 % of its energy), which makes it the most round-off sensitive case.
        "what": "relaxed polydisperse packing (Da = 2 delta), frictional S wave",
        "input": "inputs/poly_p_wave_da2.toml",
        "sets": FRICTIONAL + ["source.velocity=[0.01, 0.0, 0.0]"],
        "packing": True,
        "lever_arm": "radius",
        "fields": ["v_x", "w_y"],
        "tolerance": 3e-5,
    },
    "wall_p_wave": {
        # Walls instead of fixed layers (fix wall/gran hooke): the lattice's overlap pushes
        # the end layers against the walls from t = 0 and the pulse reflects off them, so
        # the wall contacts carry most of the motion. 60 layers: the pulse meets the upper
        # wall and comes back within the 1.5 ms. Compared at the layers next to both walls
        # and in the middle.
        "what": "frictionless P wave between two fixed walls (fix wall/gran hooke)",
        "input": "inputs/fcc_p_wave.toml",
        "sets": ["packing.fixed_layers=[]", "packing.layers=60", 'walls.z_lower.control="fixed"',
                 'walls.z_upper.control="fixed"'],
        "fields": ["v_z:1+30+59"],
        "tolerance": 3e-6,
    },
    "wall_s_wave": {
        # Frictional walls (kt = 0.2 kn, mu = 0.5: fix wall/gran hooke/history): the S wave
        # reflects off walls whose springs hold the end layers.
        "what": "frictional S wave between two frictional fixed walls (wall/gran hooke/history)",
        "input": "inputs/fcc_s_wave_kt02.toml",
        "sets": FRICTIONAL + ["packing.fixed_layers=[]", "packing.layers=60",
                              "walls.z_lower.kt=2.0e4", "walls.z_lower.mu=0.5",
                              "walls.z_upper.kt=2.0e4", "walls.z_upper.mu=0.5"],
        "lever_arm": "radius",
        "fields": ["v_x:1+30+59", "w_y:1+30+59"],
        "tolerance": 3e-8,
    },
}
