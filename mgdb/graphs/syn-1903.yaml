id: syn-1903
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: a_pose+kick_r+a_pose+walk_r
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: a_pose
  leg_pose: kick_r
  left_arm_pose: a_pose
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_B, length: 0.16549102473411484, volume: 0.10591458805744523,
  height: 0.7091836734693878}
- {id: 1, label: LEG_B, length: 0.24668484985358805, volume: 0.23431594860166294,
  height: 0.4008451865594723}
- {id: 2, label: BODY, length: 0.0789882900498721, volume: 0.19028722600151174, height: 0.6820887445887445}
- {id: 3, label: LEG_A, length: 0.2638996992099674, volume: 0.2468820861678005, height: 0.25748917748917755}
- {id: 4, label: HEAD, length: 0.08461884823576035, volume: 0.12188208616780047, height: 0.9017857142857142}
- {id: 5, label: ARM_A, length: 0.1603172879166973, volume: 0.1007180650037793, height: 0.7592407592407593}
edges:
- [0, 2]
- [0, 4]
- [0, 5]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
- [2, 5]
- [4, 5]
