id: syn-2324
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+walk_r+a_pose+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: walk_r
  left_arm_pose: a_pose
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1935526321797032, volume: 0.11979205906727944, height: 0.8407704654895666}
- {id: 1, label: LEG_B, length: 0.23957290379823942, volume: 0.24018684547577793,
  height: 0.22830504422663153}
- {id: 2, label: BODY, length: 0.07225534370234965, volume: 0.17946206584796204, height: 0.5674157303370786}
- {id: 3, label: UNLABELED, length: 0.013073532386462616, volume: 0.006403978000452046,
  height: 0.6629213483146067}
- {id: 4, label: HEAD, length: 0.08025339382679794, volume: 0.1277781963384314, height: 0.7640449438202246}
- {id: 5, label: LEG_A, length: 0.23743411638797116, volume: 0.23672116326376857,
  height: 0.24157303370786515}
- {id: 6, label: ARM_A, length: 0.16385807771847613, volume: 0.08965569200632864,
  height: 0.6292134831460673}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
