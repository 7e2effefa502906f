id: syn-3733
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_r+hands_on_hips+kick_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_r
  left_arm_pose: hands_on_hips
  right_arm_pose: kick_r
nodes:
- {id: 0, label: UNLABELED, length: 0.020533917736602694, volume: 0.0013759272553242404,
  height: 0.7111111111111111}
- {id: 1, label: UNLABELED, length: 0.01531146288555601, volume: 0.0008375209380234506,
  height: 0.7191358024691358}
- {id: 2, label: ARM_B, length: 0.18134620833978057, volume: 0.11198851399856426,
  height: 0.7920142364586811}
- {id: 3, label: LEG_B, length: 0.22839490031821058, volume: 0.24150514477147644,
  height: 0.2505446623093681}
- {id: 4, label: LOWBODY, length: 0.06373885971584134, volume: 0.14955731036133046,
  height: 0.6486625514403292}
- {id: 5, label: BODY, length: 0.014034510430792416, volume: 0.017049533381191674,
  height: 0.7654320987654322}
- {id: 6, label: UNLABELED, length: 0.01531146288555601, volume: 0.007118927973199331,
  height: 0.5432098765432098}
- {id: 7, label: HEAD, length: 0.08555550757885959, volume: 0.12245752572385739, height: 0.8946044810242342}
- {id: 8, label: LEG_A, length: 0.19632056625408212, volume: 0.19891122278056952,
  height: 0.26627384960718303}
- {id: 9, label: ARM_A, length: 0.1794526038547187, volume: 0.14919837281646328, height: 0.7143548777535704}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [2, 4]
- [2, 5]
- [3, 4]
- [3, 6]
- [4, 5]
- [4, 6]
- [5, 7]
- [5, 9]
- [6, 8]
- [6, 9]
- [7, 9]
- [8, 9]
