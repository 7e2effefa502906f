id: syn-1406
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_raised+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_raised
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.1733017426442317, volume: 0.09590152847287975, height: 0.8190401258851298}
- {id: 1, label: LEG_B, length: 0.24768762536505856, volume: 0.23251724604355473,
  height: 0.21438250096786682}
- {id: 2, label: BODY, length: 0.0833400427356044, volume: 0.21642093872582174, height: 0.5490196078431373}
- {id: 3, label: HEAD, length: 0.07976941455311462, volume: 0.11767888543216556, height: 0.7614329268292683}
- {id: 4, label: LEG_A, length: 0.24259943205775897, volume: 0.24523197619369674,
  height: 0.24732076866223215}
- {id: 5, label: ARM_A, length: 0.1733017426442317, volume: 0.0922494251318815, height: 0.8190401258851298}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
