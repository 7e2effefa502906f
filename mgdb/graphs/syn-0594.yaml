id: syn-0594
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.17139919575402762, volume: 0.1027808676307008, height: 0.7627397260273973}
- {id: 1, label: LEG_B, length: 0.2553671241971841, volume: 0.24204671857619584, height: 0.40699351117519833}
- {id: 2, label: LOWBODY, length: 0.0775634298798757, volume: 0.13948832035595107,
  height: 0.6582367404285214}
- {id: 3, label: BODY, length: 0.030810332049084812, volume: 0.03192436040044495,
  height: 0.7799086757990866}
- {id: 4, label: HEAD_UPARM, length: 0.08794463845158595, volume: 0.14961067853170193,
  height: 0.904109589041096}
- {id: 5, label: LEG_A, length: 0.28078114004025595, volume: 0.24193548387096778,
  height: 0.26891006551518754}
- {id: 6, label: ARM_A, length: 0.09613413962798577, volume: 0.09221357063403783,
  height: 0.7223173515981736}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
