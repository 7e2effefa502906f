id: syn-1590
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: squat+walk_l+squat+a_pose
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: squat
  leg_pose: walk_l
  left_arm_pose: squat
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16830842092673828, volume: 0.08769525897506165,
  height: 0.7495039682539684}
- {id: 1, label: LOWBODY, length: 0.08028607513540575, volume: 0.21594957522608932,
  height: 0.6736111111111112}
- {id: 2, label: LEG_B, length: 0.22122757985664737, volume: 0.21841600438476294,
  height: 0.2839147286821705}
- {id: 3, label: BODY, length: 0.011923038036832324, volume: 0.014798574952041654,
  height: 0.7916666666666666}
- {id: 4, label: HEAD, length: 0.08264873091936817, volume: 0.1151000274047684, height: 0.9027777777777778}
- {id: 5, label: LEG_A, length: 0.24376557111961822, volume: 0.25171279802685664,
  height: 0.27372685185185186}
- {id: 6, label: ARM_A, length: 0.19184058400539014, volume: 0.09632776103041928,
  height: 0.8510802469135802}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [1, 6]
- [2, 5]
- [3, 4]
- [3, 6]
