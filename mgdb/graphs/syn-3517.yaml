id: syn-3517
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+walk_r+t_pose+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: walk_r
  left_arm_pose: t_pose
  right_arm_pose: lunge_l
nodes:
- {id: 0, label: UNLABELED, length: 0.030145749631272402, volume: 0.002550091074681238,
  height: 0.9071134626690184}
- {id: 1, label: ARM_B, length: 0.16246495271801198, volume: 0.10315725561627198,
  height: 0.8566100823045268}
- {id: 2, label: UNLABELED, length: 0.020128030825777382, volume: 0.0010321797207043107,
  height: 0.9053497942386831}
- {id: 3, label: LEG_B, length: 0.2312903344847269, volume: 0.2415907710989678, height: 0.2505446623093681}
- {id: 4, label: BODY, length: 0.07254499222071677, volume: 0.17504553734061928, height: 0.655047204066812}
- {id: 5, label: HEAD, length: 0.0883082035890954, volume: 0.12374013357619913, height: 0.8882391163092918}
- {id: 6, label: LEG_A, length: 0.2121243197586464, volume: 0.23964784456587732, height: 0.27858293075684387}
- {id: 7, label: ARM_A, length: 0.18299341677175265, volume: 0.1132361870066788, height: 0.8333333333333331}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 5]
- [1, 7]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [4, 7]
- [5, 7]
