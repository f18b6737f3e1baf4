offpolicy:
  augment: shift
  train_freq: 2
