id: syn-2792
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+knee_raised_l+arm_raised_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: knee_raised_l
  left_arm_pose: arm_raised_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: ARM_B, length: 0.16985035113128832, volume: 0.09306866254474455,
  height: 0.7073593073593072}
- {id: 1, label: LEG_B, length: 0.2598476998639682, volume: 0.2604403948367502, height: 0.2241916015500921}
- {id: 2, label: BODY, length: 0.07589605350640086, volume: 0.1807137433561124, height: 0.5709175084175084}
- {id: 3, label: HEAD, length: 0.07984301540349975, volume: 0.11497993274758651, height: 0.7468805704099821}
- {id: 4, label: LEG_A, length: 0.22657341492915967, volume: 0.24959323136999675,
  height: 0.3800415502543161}
- {id: 5, label: ARM_A, length: 0.18798946516568318, volume: 0.10120403514480963,
  height: 0.8240740740740741}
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
