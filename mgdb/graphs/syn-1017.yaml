id: syn-1017
topology: ARM+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_on_body_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_A, length: 0.32406175272406784, volume: 0.10936940164815481,
  height: 0.7213089802130899}
- {id: 1, label: BODY_LEGS, length: 0.513593111721711, volume: 0.6991221784306701,
  height: 0.37710596756416315}
- {id: 2, label: HEAD_UPARM, length: 0.16234513555422117, volume: 0.1915084199211752,
  height: 0.8901423583131883}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
