id: syn-1653
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+knee_raised_l+hands_on_head+arms_raised
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: knee_raised_l
  left_arm_pose: hands_on_head
  right_arm_pose: arms_raised
nodes:
- {id: 0, label: ARM_A, length: 0.18142081542796717, volume: 0.09839167455061495,
  height: 0.8336353751359188}
- {id: 1, label: LEG_B, length: 0.25986835418228477, volume: 0.2616569806730639, height: 0.2280237937871778}
- {id: 2, label: BODY, length: 0.07852765275734007, volume: 0.18962021894850656, height: 0.5961665565102446}
- {id: 3, label: LEG_A, length: 0.21451990250439562, volume: 0.2412488174077578, height: 0.4107974787613045}
- {id: 4, label: HEAD_UPARM, length: 0.26566327512801247, volume: 0.20908230842005676,
  height: 0.7911577918905714}
edges:
- [0, 2]
- [0, 4]
- [1, 2]
- [1, 3]
- [2, 3]
- [2, 4]
