id: syn-2298
topology: ARM*2+BODY_LEGS+HEAD/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24837346073349598, volume: 0.13397883359603693,
  height: 0.9083139083139083}
- {id: 1, label: BODY_LEGS, length: 0.38313303269553983, volume: 0.6435487502814682,
  height: 0.34839234839234845}
- {id: 2, label: HEAD, length: 0.12012004583746835, volume: 0.09532387600390303, height: 0.8774928774928774}
- {id: 3, label: ARM_A, length: 0.24837346073349595, volume: 0.12714854011859192,
  height: 0.9083139083139083}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
