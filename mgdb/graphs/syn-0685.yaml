id: syn-0685
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.15934436834951085, volume: 0.10773480662983424,
  height: 0.7641908212560385}
- {id: 1, label: LEG_B, length: 0.25975275926081726, volume: 0.2314917127071823, height: 0.2605218855218855}
- {id: 2, label: BODY, length: 0.08176874034619246, volume: 0.21303867403314913, height: 0.6674382716049384}
- {id: 3, label: HEAD, length: 0.08375705108278933, volume: 0.11933701657458563, height: 0.9013888888888889}
- {id: 4, label: LEG_A, length: 0.25627959201994766, volume: 0.23558011049723754,
  height: 0.27789069557362245}
- {id: 5, label: ARM_A, length: 0.15909748894074244, volume: 0.09281767955801104,
  height: 0.7130555555555556}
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
