# ERRT preset "conservative": distance and actuation weigh more (see docs/planner.md, "Presets").
# On the 30 %-explored paper cave at the defaults, candidate lengths span about 7 m, gains about 36 voxels and
# J_a about 5: with K_d = K_a = 2 and K_nu = 0.25 the weighted length (about 14) and actuation (about 10) spans
# exceed the gain span (about 9), so a short, smooth path that still sees unknown space wins.
# Sensor, map and NMPC settings keep their defaults (they describe the robot, not the strategy).
n_goal: 40
K_d: 2.0            # distance weight
K_nu: 0.25          # information-gain weight
K_a: 2.0            # actuation weight
iter: 1500
