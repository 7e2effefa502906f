id: syn-1687
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_A, length: 0.18410582987076757, volume: 0.1031683686829013, height: 0.9022620571916348}
- {id: 1, label: LEG_B, length: 0.25251722805582577, volume: 0.2250589159465829, height: 0.24759669125866307}
- {id: 2, label: BODY, length: 0.08751981937496471, volume: 0.22073841319717205, height: 0.6403234220135628}
- {id: 3, label: HEAD_UPARM, length: 0.22852730143323705, volume: 0.21366849960722703,
  height: 0.8983903420523139}
- {id: 4, label: LEG_A, length: 0.24732982126520486, volume: 0.2373658025661168, height: 0.2856380708493385}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
