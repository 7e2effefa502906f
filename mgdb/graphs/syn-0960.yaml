id: syn-0960
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.18725276539964153, volume: 0.10970721505751133,
  height: 0.6185002736726875}
- {id: 1, label: LEG_B, length: 0.23762308754552816, volume: 0.22255141164168699,
  height: 0.23214285714285715}
- {id: 2, label: LOWBODY, length: 0.08111818848184736, volume: 0.2082607180202161,
  height: 0.5540674603174603}
- {id: 3, label: BODY, length: 0.01906993414563916, volume: 0.02291739281979784, height: 0.6679894179894179}
- {id: 4, label: HEAD, length: 0.07543311428339528, volume: 0.12016382014639247, height: 0.7675736961451247}
- {id: 5, label: LEG_A, length: 0.24215182584816328, volume: 0.23109097246427326,
  height: 0.2213718820861678}
- {id: 6, label: ARM_A, length: 0.15735108429578543, volume: 0.085308469850122, height: 0.8450911228689009}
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
