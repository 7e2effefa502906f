id: syn-0624
topology: HEAD_BODY_ARMS+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_crossed+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_crossed
  leg_pose: lunge_l
nodes:
- {id: 0, label: LEG_B, length: 0.3590140343340733, volume: 0.25701844849318206, height: 0.2574013157894736}
- {id: 1, label: HEAD_BODY_ARMS, length: 0.2790406394612556, volume: 0.5089950727626904,
  height: 0.7578124999999998}
- {id: 2, label: LEG_A, length: 0.361945326204671, volume: 0.23398647874412742, height: 0.2572408536585365}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
