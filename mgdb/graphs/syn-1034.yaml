id: syn-1034
topology: ARM*2+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arms_on_body+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arms_on_body
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.155429072536654, volume: 0.10606591865357642, height: 0.7132420091324202}
- {id: 1, label: BODY_LEGS, length: 0.5102653735512775, volume: 0.5910764375876577,
  height: 0.3635029354207436}
- {id: 2, label: HEAD_UPARM, length: 0.17189706366958318, volume: 0.1992461430575035,
  height: 0.882800608828006}
- {id: 3, label: ARM_A, length: 0.1624084902424853, volume: 0.10361150070126225, height: 0.7141552511415525}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
