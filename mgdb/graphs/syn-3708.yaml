id: syn-3708
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+arms_raised
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_B, length: 0.1976329394838215, volume: 0.10850439882697946, height: 0.827190827190827}
- {id: 1, label: LEG_B, length: 0.2408827156285896, volume: 0.2718108504398827, height: 0.22850297850297846}
- {id: 2, label: BODY, length: 0.06687300596098475, volume: 0.1494379276637341, height: 0.5658810325476992}
- {id: 3, label: HEAD_UPARM, length: 0.1697590555010466, volume: 0.14607771260997066,
  height: 0.7898428731762064}
- {id: 4, label: ARM_A, length: 0.09851952055021464, volume: 0.09316959921798632,
  height: 0.7171717171717172}
- {id: 5, label: LEG_A, length: 0.1971734106914788, volume: 0.22788367546432062, height: 0.3836780503447169}
- {id: 6, label: UNLABELED, length: 0.029159352183864205, volume: 0.003115835777126099,
  height: 0.7929292929292929}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
