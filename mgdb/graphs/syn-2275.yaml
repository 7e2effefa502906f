id: syn-2275
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.24482609196672886, volume: 0.10618798757858064,
  height: 0.7479557479557478}
- {id: 1, label: BODY, length: 0.045173622715396586, volume: 0.04392940998257972,
  height: 0.7467532467532467}
- {id: 2, label: HEAD_UPARM, length: 0.1398745355370571, volume: 0.1670832386578808,
  height: 0.8896103896103896}
- {id: 3, label: BODY_LEGS, length: 0.45626918125989896, volume: 0.6062258577596001,
  height: 0.33333333333333337}
- {id: 4, label: ARM_A, length: 0.11385656852091856, volume: 0.07657350602135879,
  height: 0.7040816326530613}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 3]
- [1, 4]
- [3, 4]
