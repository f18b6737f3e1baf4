offpolicy:
  n_step: 3
