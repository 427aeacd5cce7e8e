# NMPC settings for `errt nmpc --config`: a shorter horizon; the paper's Ts and u_ref, the authors' weights and bounds.
n_p: 20
Ts: 0.5
Q_x: [30, 30, 30, 2, 2, 2, 4, 4]
Q_u: [2, 2, 2]
Q_du: [2, 2, 2]
u_ref: [9.81, 0, 0]
u_min: [5, -0.7, -0.7]
u_max: [13.5, 0.7, 0.7]
g: 9.81
A: [0.1, 0.1, 0.2]
tau_phi: 0.5
tau_theta: 0.5
K_phi: 1
K_theta: 1
solver:
  tolerance: 1.0e-6
  max_iterations: 100
  hessian: exact
