id: syn-0809
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.16169188600875228, volume: 0.10777716492002208,
  height: 0.8437500000000002}
- {id: 1, label: LEG_B, length: 0.24782553526390413, volume: 0.24522890237175957,
  height: 0.2722829212190913}
- {id: 2, label: BODY, length: 0.0687064072312101, volume: 0.1650303364589079, height: 0.6689189189189191}
- {id: 3, label: HEAD, length: 0.08256289656112294, volume: 0.1227799227799228, height: 0.8910969793322733}
- {id: 4, label: ARM_A, length: 0.19407390534748237, volume: 0.16436845008273582,
  height: 0.7267736486486487}
- {id: 5, label: LEG_A, length: 0.24513936958752827, volume: 0.19481522338665197,
  height: 0.2594594594594594}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 4]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 4]
- [4, 5]
