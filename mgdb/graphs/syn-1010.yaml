id: syn-1010
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.15585482868544492, volume: 0.09856025595449698,
  height: 0.5939990623534926}
- {id: 1, label: HEAD, length: 0.08949448441258008, volume: 0.1260220405261287, height: 0.7459915611814346}
- {id: 2, label: BODY, length: 0.08205571634270827, volume: 0.18085673658016352, height: 0.5451476793248945}
- {id: 3, label: ARM_A, length: 0.1924800918153816, volume: 0.11908993956629933, height: 0.8393987341772151}
- {id: 4, label: LEG_B, length: 0.24842966765356958, volume: 0.2484891574831141, height: 0.2266131522074714}
- {id: 5, label: LEG_A, length: 0.2316852110903156, volume: 0.22698186988979735, height: 0.23865390552639698}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
