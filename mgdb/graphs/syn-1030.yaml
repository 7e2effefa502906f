id: syn-1030
topology: ARM*2+BODY+BODY_LEGS+HEAD_UPARM/c0
provenance:
  kind: synthetic
  unit: mix
  name: upper_arm_on_body_l+legs_together
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: upper_arm_on_body_l
  leg_pose: legs_together
nodes:
- {id: 0, label: ARM_B, length: 0.28126318747183177, volume: 0.1004847950639048, height: 0.7210045662100457}
- {id: 1, label: BODY, length: 0.01956468985335047, volume: 0.022124283825473774,
  height: 0.7519025875190258}
- {id: 2, label: BODY_LEGS, length: 0.42788357444530367, volume: 0.6156897311591009,
  height: 0.3565794935657949}
- {id: 3, label: HEAD_UPARM, length: 0.14550009784437132, volume: 0.16703393565447333,
  height: 0.8835616438356165}
- {id: 4, label: ARM_A, length: 0.1257884503851428, volume: 0.09466725429704714, height: 0.7120243531202434}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
