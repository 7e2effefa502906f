id: syn-2511
topology: ARM+BODY_ARM+HEAD+HEAD_UPARM+LEG*2+LOWARM/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+squat+hands_on_head+arm_on_body_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: squat
  left_arm_pose: hands_on_head
  right_arm_pose: arm_on_body_r
nodes:
- {id: 0, label: LEG_B, length: 0.23910457941976634, volume: 0.2618261826182618, height: 0.2676547515257192}
- {id: 1, label: HEAD_UPARM, length: 0.11842148148235518, volume: 0.17293729372937292,
  height: 0.8225806451612901}
- {id: 2, label: BODY_ARM, length: 0.06501150309142617, volume: 0.1265126512651265,
  height: 0.5806451612903225}
- {id: 3, label: LEG_A, length: 0.25330952012823554, volume: 0.2770810414374771, height: 0.2737691001697793}
- {id: 4, label: ARM_A, length: 0.11991517117655519, volume: 0.09644297763109644,
  height: 0.793168880455408}
- {id: 5, label: HEAD, length: 0.09489771444220083, volume: 0.02156215621562156, height: 0.9225806451612902}
- {id: 6, label: LOWARM_A, length: 0.10934003025946089, volume: 0.04363769710304364,
  height: 0.9734345351043643}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 6]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
