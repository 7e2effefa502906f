id: syn-1107
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arms_forward+walk_l+arms_forward+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arms_forward
  leg_pose: walk_l
  left_arm_pose: arms_forward
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1851605113982137, volume: 0.1062071390891507, height: 0.7319086935405537}
- {id: 1, label: LEG_B, length: 0.2342986511962886, volume: 0.22296465623351502, height: 0.2746478873239437}
- {id: 2, label: BODY, length: 0.08073136573980268, volume: 0.2034464568313698, height: 0.6558098591549295}
- {id: 3, label: HEAD, length: 0.08407569718706791, volume: 0.1317918058730438, height: 0.8934859154929576}
- {id: 4, label: LEG_A, length: 0.238764030747108, volume: 0.2330754352030948, height: 0.26190476190476186}
- {id: 5, label: ARM_A, length: 0.1769697437315192, volume: 0.10251450676982592, height: 0.8393485915492959}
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
