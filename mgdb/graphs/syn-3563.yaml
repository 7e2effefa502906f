id: syn-3563
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+t_pose+arm_raised_l+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: t_pose
  left_arm_pose: arm_raised_l
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1909930054066796, volume: 0.11895137320175961, height: 0.7182241317579664}
- {id: 1, label: LEG_B, length: 0.24248965093991412, volume: 0.24509570800142674,
  height: 0.22660762418174815}
- {id: 2, label: LOWBODY, length: 0.06837525860564414, volume: 0.17013434787777912,
  height: 0.561624649859944}
- {id: 3, label: BODY, length: 0.019628839303478394, volume: 0.02883129235524908,
  height: 0.6675170068027211}
- {id: 4, label: LEG_A, length: 0.24211369715717684, volume: 0.2355249078587564, height: 0.22660762418174815}
- {id: 5, label: HEAD, length: 0.07981218228772131, volume: 0.12025918440137917, height: 0.7653061224489796}
- {id: 6, label: ARM_A, length: 0.15658736629938566, volume: 0.08120318630364999,
  height: 0.8418367346938775}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [3, 5]
- [3, 6]
- [5, 6]
