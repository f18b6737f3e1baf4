offpolicy:
  augment: shift
