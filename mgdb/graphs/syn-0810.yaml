id: syn-0810
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1814885530227803, volume: 0.10396094530123154, height: 0.7226702508960573}
- {id: 1, label: LEG_B, length: 0.22886797297445519, volume: 0.2206812382114723, height: 0.2777777777777778}
- {id: 2, label: BODY, length: 0.07525059568229019, volume: 0.19749251081770774, height: 0.6605902777777778}
- {id: 3, label: HEAD, length: 0.08057559038261662, volume: 0.12193498280261843, height: 0.8949652777777777}
- {id: 4, label: LOWBODY, length: 0.01034544785017071, volume: 0.012426495062687228,
  height: 0.5462962962962963}
- {id: 5, label: ARM_A, length: 0.19804541094529118, volume: 0.15544213913236438,
  height: 0.7296006944444445}
- {id: 6, label: LEG_A, length: 0.22542642914239583, volume: 0.18806168867191833,
  height: 0.253875968992248}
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
- [4, 5]
- [4, 6]
- [5, 6]
