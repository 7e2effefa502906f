id: syn-2532
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+squat+head_on_shoulder_l+wave_r
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: squat
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: wave_r
nodes:
- {id: 0, label: UNLABELED, length: 0.025695392978036035, volume: 0.0007922788821665225,
  height: 0.9840686274509803}
- {id: 1, label: ARM_A, length: 0.2053225538299277, volume: 0.12172284644194757, height: 0.7829768270944741}
- {id: 2, label: LEG_B, length: 0.22306679789590028, volume: 0.2636848170556036, height: 0.24729102167182662}
- {id: 3, label: BODY, length: 0.0662680918253737, volume: 0.13468740996830886, height: 0.5227591036414566}
- {id: 4, label: LEG_A, length: 0.22628567887599574, volume: 0.25641025641025644,
  height: 0.2444356120826709}
- {id: 5, label: HEAD_UPARM, length: 0.25336148459476665, volume: 0.2227023912417171,
  height: 0.8011855905152759}
edges:
- [0, 1]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 4]
- [3, 4]
- [3, 5]
