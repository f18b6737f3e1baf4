# The default difficulty ladder of `passnav train --curriculum ladder` (a LadderConfig).
# Each stage: GeneratorConfig overrides (walls, passage size, offset ranges, shift bounds,
# shape), plus image-noise strength and wind gusts (m/s^2) as domain randomisation.
# The last stage is the distribution of levels/main, gen1 and gen2 (5 walls, 2 m passages,
# +-1.5 m lateral, +-0.8 m vertical, shifts <= 1.2 / 0.8 m), both shapes, 15 % noise.
# Promotion: success >= promote_above over a full window of episodes at the current stage;
# demotion: success < demote_below. The window restarts at every stage change.
window: 30
promote_above: 0.7
demote_below: 0.3
seed: 100          # levels use generator seed 100 + the run's seed
stages:
  - name: centred
    generator: {walls: 3, passage_size: [2.4, 2.4], lateral_offset: [-0.3, 0.3],
                vertical_offset: [-0.2, 0.2], shape: mixed}
  - name: small
    generator: {walls: 4, passage_size: [2.2, 2.2], lateral_offset: [-0.7, 0.7],
                vertical_offset: [-0.4, 0.4], max_lateral_shift: 0.7, max_vertical_shift: 0.4,
                shape: mixed}
  - name: medium
    generator: {walls: 5, lateral_offset: [-1.0, 1.0], vertical_offset: [-0.6, 0.6],
                max_lateral_shift: 0.9, max_vertical_shift: 0.6, shape: mixed}
  - name: full
    generator: {walls: 5, shape: mixed}
  - name: full-noisy
    generator: {walls: 5, shape: mixed}
    noise: 0.1
  - name: full-noise15
    generator: {walls: 5, shape: mixed}
    noise: 0.15
