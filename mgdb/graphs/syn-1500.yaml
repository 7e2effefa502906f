id: syn-1500
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_l+t_pose+rest
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_l
  left_arm_pose: t_pose
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.16094912836520314, volume: 0.09052239797952943,
  height: 0.7713513513513514}
- {id: 1, label: LEG_B, length: 0.23639567303685968, volume: 0.22570782932340822,
  height: 0.27634611355541583}
- {id: 2, label: HEAD, length: 0.073169996998349, volume: 0.11112588063272631, height: 0.9111969111969112}
- {id: 3, label: BODY, length: 0.09306370921884037, volume: 0.23022730293765786, height: 0.6826826826826827}
- {id: 4, label: ARM_A, length: 0.17959948531171457, volume: 0.1022198590987638, height: 0.8497615262321145}
- {id: 5, label: LEG_A, length: 0.2568220070690332, volume: 0.2401967300279144, height: 0.2608778991757714}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
