id: syn-1750
topology: ARM+BODY+HEAD_UPARM+LEG*2+LOWARM/c0
provenance:
  kind: synthetic
  unit: variant
  name: arm_on_body_r~1-0
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: arm_on_body
  seed: 1
  index: 0
  pose: arm_on_body_r
  jitter_deg: 10.0
nodes:
- {id: 0, label: LOWARM_A, length: 0.09820427751901978, volume: 0.09312539213050103,
  height: 0.6526898734177214}
- {id: 1, label: LEG_B, length: 0.26258400315853053, volume: 0.20919602043560098,
  height: 0.2672591794595564}
- {id: 2, label: LOWBODY, length: 0.035372806145611266, volume: 0.06139643273281348,
  height: 0.6063893911995177}
- {id: 3, label: BODY, length: 0.07040925379560359, volume: 0.13749215738997939, height: 0.7155414908579464}
- {id: 4, label: HEAD_UPARM, length: 0.09233085584241257, volume: 0.18221744196468587,
  height: 0.8982377761231075}
- {id: 5, label: LEG_A, length: 0.26449007629181537, volume: 0.22497087030563773,
  height: 0.26380098452883266}
- {id: 6, label: ARM_A, length: 0.17660872724700688, volume: 0.09160168504078156,
  height: 0.8061793929495032}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 6]
