id: syn-2314
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+knee_raised_r+t_pose+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: knee_raised_r
  left_arm_pose: t_pose
  right_arm_pose: wave_r
nodes:
- {id: 0, label: ARM_B, length: 0.20651740422779458, volume: 0.10876435674092347,
  height: 0.8294573643410853}
- {id: 1, label: LEG_B, length: 0.20835820717187695, volume: 0.23695367301318124,
  height: 0.4244186046511627}
- {id: 2, label: BODY, length: 0.07151943835179536, volume: 0.15532259307793111, height: 0.6054263565891473}
- {id: 3, label: HEAD, length: 0.09034344890749585, volume: 0.13019347876358592, height: 0.8074935400516796}
- {id: 4, label: LEG_A, length: 0.23871875582308985, volume: 0.2540661373622139, height: 0.2507267441860465}
- {id: 5, label: ARM_A, length: 0.18454274551794728, volume: 0.1146997610421645, height: 0.7640218878248974}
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
