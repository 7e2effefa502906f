id: syn-3092
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: BODY, length: 0.05428556634030798, volume: 0.06266164191236237, height: 0.7378048780487805}
- {id: 1, label: ARM_B, length: 0.26580896335888177, volume: 0.09524865144461686,
  height: 0.7413155949741317}
- {id: 2, label: HEAD_UPARM, length: 0.133349043815791, volume: 0.17231951525899653,
  height: 0.8902439024390244}
- {id: 3, label: BODY_LEGS, length: 0.4052361291456787, volume: 0.5945466637109289,
  height: 0.3359756097560976}
- {id: 4, label: ARM_A, length: 0.14132029733934068, volume: 0.07522352767309541,
  height: 0.7091463414634146}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [3, 4]
