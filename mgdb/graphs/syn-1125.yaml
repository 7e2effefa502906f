id: syn-1125
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+walk_r+arm_raised_l+lunge_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: walk_r
  left_arm_pose: arm_raised_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.17763088079357225, volume: 0.1100507791980389, height: 0.7344006568144501}
- {id: 1, label: LEG_B, length: 0.24404217437918738, volume: 0.23699877429521982,
  height: 0.22165532879818584}
- {id: 2, label: LOWBODY, length: 0.07915043601419328, volume: 0.1990894764489582,
  height: 0.5535714285714286}
- {id: 3, label: BODY, length: 0.025097007047616946, volume: 0.02906671336018211,
  height: 0.6626984126984127}
- {id: 4, label: HEAD, length: 0.07602197986917698, volume: 0.12213272631763265, height: 0.7675736961451247}
- {id: 5, label: LEG_A, length: 0.23947808266235515, volume: 0.2171248467869025, height: 0.23214285714285715}
- {id: 6, label: ARM_A, length: 0.15857943923389808, volume: 0.08553668359306603,
  height: 0.8450911228689009}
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
