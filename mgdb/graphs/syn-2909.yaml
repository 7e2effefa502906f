id: syn-2909
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+t_pose+hands_on_hips+t_pose
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: t_pose
  left_arm_pose: hands_on_hips
  right_arm_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.18154754328936326, volume: 0.0971518987341772, height: 0.8409565580618212}
- {id: 1, label: LEG_B, length: 0.2372555367923329, volume: 0.2568565400843882, height: 0.27050264550264547}
- {id: 2, label: BODY, length: 0.013569535209856081, volume: 0.012552742616033754,
  height: 0.7870370370370371}
- {id: 3, label: LOWBODY, length: 0.06435064159713665, volume: 0.16666666666666666,
  height: 0.6785714285714285}
- {id: 4, label: HEAD, length: 0.0734401701110894, volume: 0.10886075949367087, height: 0.904295051353875}
- {id: 5, label: LOWBODY, length: 0.017438925144852718, volume: 0.018776371308016876,
  height: 0.5654761904761905}
- {id: 6, label: ARM_A, length: 0.19258103620788877, volume: 0.14599156118143458,
  height: 0.7258687258687258}
- {id: 7, label: LEG_A, length: 0.21981661164748023, volume: 0.1931434599156118, height: 0.25280112044817926}
edges:
- [0, 2]
- [0, 4]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [2, 6]
- [3, 5]
- [3, 6]
- [5, 6]
- [5, 7]
- [6, 7]
