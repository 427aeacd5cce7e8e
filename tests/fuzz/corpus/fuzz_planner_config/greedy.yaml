# ERRT preset "greedy": information first (see docs/planner.md, "Presets").
# On the 30 %-explored paper cave at the defaults, candidate lengths span about 7 m, gains about 36 voxels and
# J_a about 5: with K_nu = 2 the gain term spans about 70, ten times the weighted length and actuation spans,
# so the candidate that sees the most unknown space wins unless another is nearly as good and much shorter.
# Sensor, map and NMPC settings keep their defaults (they describe the robot, not the strategy).
n_goal: 60          # more goals: more chances of a high-gain viewpoint
K_d: 0.5            # distance weight
K_nu: 2.0           # information-gain weight
K_a: 0.5            # actuation weight
iter: 1500
