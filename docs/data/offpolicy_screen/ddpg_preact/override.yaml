offpolicy:
  augment: shift
  actor_preact_penalty: 0.1
