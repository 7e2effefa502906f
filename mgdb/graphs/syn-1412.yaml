id: syn-1412
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.16429915528054073, volume: 0.09527508090614888,
  height: 0.5682191780821917}
- {id: 1, label: LEG_B, length: 0.23957022395058203, volume: 0.26032362459546926,
  height: 0.19655941382605926}
- {id: 2, label: BODY, length: 0.08648764614000468, volume: 0.20258899676375405, height: 0.49395648670427067}
- {id: 3, label: HEAD, length: 0.08377723866017876, volume: 0.1025242718446602, height: 0.7320205479452055}
- {id: 4, label: LEG_A, length: 0.24295739008656395, volume: 0.2451779935275081, height: 0.19624084103217584}
- {id: 5, label: ARM_A, length: 0.18290834588212998, volume: 0.09411003236245954,
  height: 0.7853881278538813}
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
