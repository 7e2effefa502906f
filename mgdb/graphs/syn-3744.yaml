id: syn-3744
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+t_pose+head_on_shoulder_l+knee_raised_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: t_pose
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: knee_raised_r
nodes:
- {id: 0, label: UNLABELED, length: 0.03420208371557401, volume: 0.0007133515634288432,
  height: 0.8271604938271607}
- {id: 1, label: ARM_A, length: 0.17448541970940398, volume: 0.11752467007490192,
  height: 0.8455504115226339}
- {id: 2, label: LEG_B, length: 0.256386206376088, volume: 0.24450124836523596, height: 0.27416724901001627}
- {id: 3, label: BODY, length: 0.0764181418346572, volume: 0.17596005231244796, height: 0.6856424325560129}
- {id: 4, label: HEAD_UPARM, length: 0.20251944086599713, volume: 0.22583521578884794,
  height: 0.9456990866204958}
- {id: 5, label: LEG_A, length: 0.2559887074982797, volume: 0.23546546189513734, height: 0.27416724901001627}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
