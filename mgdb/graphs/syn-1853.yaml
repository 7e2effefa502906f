id: syn-1853
topology: ARM+BODY_ARM+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_r+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_r
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.29565924219252665, volume: 0.26490614648509386,
  height: 0.24726775956284155}
- {id: 1, label: BODY_ARM, length: 0.08738921893398248, volume: 0.1971843945528156,
  height: 0.6058287795992715}
- {id: 2, label: HEAD_UPARM, length: 0.11571338734253216, volume: 0.17353698932646303,
  height: 0.8606557377049181}
- {id: 3, label: LEG_A, length: 0.2949686444737139, volume: 0.2601214574898786, height: 0.2468123861566485}
- {id: 4, label: ARM_A, length: 0.2062695070572447, volume: 0.10425101214574899, height: 0.7931533269045324}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
