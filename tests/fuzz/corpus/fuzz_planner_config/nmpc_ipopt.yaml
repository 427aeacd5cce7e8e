n_p: 10
solver:
  tolerance: 1e-7
  ipopt:
    max_iter: 5
    bogus: x
