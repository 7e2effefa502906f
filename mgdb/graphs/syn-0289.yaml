id: syn-0289
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+knee_raised_l+walk_r+reach_side_l
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: knee_raised_l
  left_arm_pose: walk_r
  right_arm_pose: reach_side_l
nodes:
- {id: 0, label: ARM_B, length: 0.19657116475582995, volume: 0.10510744316412333,
  height: 0.772104607721046}
- {id: 1, label: BODY, length: 0.07691507388687738, volume: 0.17595764559327312, height: 0.6858447488584474}
- {id: 2, label: LEG_B, length: 0.2677534054060272, volume: 0.2900965431329804, height: 0.27572136403380937}
- {id: 3, label: HEAD, length: 0.08353670457725702, volume: 0.11491747119277484, height: 0.9031963470319636}
- {id: 4, label: LEG_A, length: 0.22497332405400433, volume: 0.21940205543444413,
  height: 0.4401123990165088}
- {id: 5, label: ARM_A, length: 0.15025032732000412, volume: 0.09451884148240425,
  height: 0.7020547945205481}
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
