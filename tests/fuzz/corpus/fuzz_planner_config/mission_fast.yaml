# A small, fast tuning for the mission tests on tests/data/two_rooms.bt.
n_goal: 10
iter: 400
n_p: 20
mission:
  time_limit: 600
