id: syn-2859
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+walk_l+reach_side_l+a_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: walk_l
  left_arm_pose: reach_side_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18108430225393948, volume: 0.1028158377386989, height: 0.5775248933143671}
- {id: 1, label: BODY, length: 0.0838837007893772, volume: 0.18534901283849392, height: 0.5894736842105263}
- {id: 2, label: UNLABELED, length: 0.014046262141474555, volume: 0.006688963210702342,
  height: 0.6865497076023391}
- {id: 3, label: HEAD, length: 0.06731657071860606, volume: 0.108425935915417, height: 0.7734335839598999}
- {id: 4, label: LEG_B, length: 0.24623727962955927, volume: 0.2534253964829, height: 0.25263157894736843}
- {id: 5, label: ARM_A, length: 0.15576443941653811, volume: 0.08965368432409106,
  height: 0.8476023391812867}
- {id: 6, label: LEG_A, length: 0.25166744505050526, volume: 0.25364116948969684,
  height: 0.240080971659919}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [2, 3]
- [2, 5]
- [3, 5]
- [4, 6]
