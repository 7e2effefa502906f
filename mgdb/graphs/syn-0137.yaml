id: syn-0137
topology: ARM*2+BODY_LEGS+HEAD/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.23122232775290624, volume: 0.09266467065868263,
  height: 0.6392156862745099}
- {id: 1, label: HEAD, length: 0.11017555799094303, volume: 0.10404191616766467, height: 0.7756862745098041}
- {id: 2, label: BODY_LEGS, length: 0.4320838397839968, volume: 0.707185628742515,
  height: 0.3138519924098671}
- {id: 3, label: ARM_A, length: 0.22651827447215397, volume: 0.09610778443113772,
  height: 0.8305882352941175}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 3]
- [2, 3]
