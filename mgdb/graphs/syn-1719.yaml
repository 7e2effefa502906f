id: syn-1719
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_raised_l~1-1
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: free
  seed: 1
  index: 1
  pose: arm_raised_l
  jitter_deg: 10.0
nodes:
- {id: 0, label: LEG_B, length: 0.27157552996834183, volume: 0.24315879178108135,
  height: 0.2932194616977226}
- {id: 1, label: ARM_A, length: 0.18984752728079995, volume: 0.12044313985418048,
  height: 0.7543650793650793}
- {id: 2, label: BODY, length: 0.09480419537995709, volume: 0.18918663005397215, height: 0.636904761904762}
- {id: 3, label: LEG_A, length: 0.2750682914617042, volume: 0.22469463119022823, height: 0.279265873015873}
- {id: 4, label: HEAD_UPARM, length: 0.168704455909197, volume: 0.22251680712053787,
  height: 0.8630952380952381}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
