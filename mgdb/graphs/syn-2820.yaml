id: syn-2820
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+lunge_l+walk_r+hands_on_hips
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: lunge_l
  left_arm_pose: walk_r
  right_arm_pose: hands_on_hips
nodes:
- {id: 0, label: ARM_B, length: 0.20844267967026403, volume: 0.15737051792828685,
  height: 0.706963720477234}
- {id: 1, label: LEG_B, length: 0.23592141365554212, volume: 0.19742084294401344,
  height: 0.24722396815420064}
- {id: 2, label: LOWBODY, length: 0.01766423053409649, volume: 0.015202348500733907,
  height: 0.527027027027027}
- {id: 3, label: BODY, length: 0.06327021476845987, volume: 0.16072551897672469, height: 0.648048048048048}
- {id: 4, label: UNLABELED, length: 0.011431791226532914, volume: 0.005871251834766198,
  height: 0.7567567567567567}
- {id: 5, label: HEAD, length: 0.08210290184438802, volume: 0.11857831830572449, height: 0.8851351351351352}
- {id: 6, label: LEG_A, length: 0.23154236126712602, volume: 0.24910882784650873,
  height: 0.28301705961280443}
- {id: 7, label: ARM_A, length: 0.14962440703359056, volume: 0.09572237366324178,
  height: 0.6796796796796797}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 6]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 7]
- [5, 7]
