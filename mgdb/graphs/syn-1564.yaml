id: syn-1564
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+lunge_l
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: ARM_B, length: 0.20585344425814253, volume: 0.09825970548862116,
  height: 0.8844046749452152}
- {id: 1, label: LEG_B, length: 0.25396414285502655, volume: 0.24792503346720215,
  height: 0.2608778991757714}
- {id: 2, label: BODY, length: 0.09379904424044935, volume: 0.24779116465863454, height: 0.6830580580580581}
- {id: 3, label: HEAD, length: 0.0687663561059023, volume: 0.10562248995983936, height: 0.9173596673596672}
- {id: 4, label: LEG_A, length: 0.2304483454439045, volume: 0.2250334672021419, height: 0.27634611355541583}
- {id: 5, label: ARM_A, length: 0.14716866709657483, volume: 0.07536813922356092,
  height: 0.718035343035343}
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
