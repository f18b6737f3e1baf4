# NOT the paper: the paper's Table 1 PPO with two documented changes (docs/results.md).
#  - reward scale 0.1: the same optimal policy, returns 10x smaller, so the value loss
#    (30-170 in the paper run, against a policy loss of ~0.03) stops dominating the shared CNN
#    and the 0.5 gradient-norm clip;
#  - initial action std e^-1 = 0.37 instead of 1: with sigma 1 the rollout drifts ~1.3 m
#    laterally between walls (entropy was still 2.3, sigma ~0.8, after 70k steps), so rollouts
#    rarely reach the later passages.
ppo:
  log_std_init: -1.0
env:
  reward:
    scale: 0.1
