id: syn-1573
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.19023512217151467, volume: 0.09634551495016612,
  height: 0.8336353751359188}
- {id: 1, label: BODY, length: 0.08154247886139786, volume: 0.17740863787375416, height: 0.6018258426966292}
- {id: 2, label: LEG_B, length: 0.2805744678194436, volume: 0.2908970099667774, height: 0.23357821953327568}
- {id: 3, label: HEAD, length: 0.08640296041767984, volume: 0.11136212624584717, height: 0.7914325842696629}
- {id: 4, label: LEG_A, length: 0.21391216353625273, volume: 0.22764119601328905,
  height: 0.4068598462448255}
- {id: 5, label: ARM_A, length: 0.1473328071937113, volume: 0.09634551495016612, height: 0.625}
edges:
- [0, 1]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 4]
- [3, 5]
