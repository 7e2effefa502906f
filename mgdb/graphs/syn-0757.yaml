id: syn-0757
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: reach_side_l+kick_r+reach_side_l+walk_l
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: reach_side_l
  leg_pose: kick_r
  left_arm_pose: reach_side_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.15763580542054167, volume: 0.12807230243579854,
  height: 0.5411764705882353}
- {id: 1, label: LEG_B, length: 0.15740515100788638, volume: 0.08971674198170396,
  height: 0.3036199095022625}
- {id: 2, label: LEG_A, length: 0.0742360867346759, volume: 0.13215033616223962, height: 0.4464052287581699}
- {id: 3, label: LOWBODY, length: 0.07749600470032052, volume: 0.1637826518240935,
  height: 0.5817927170868347}
- {id: 4, label: BODY, length: 0.02655371598688813, volume: 0.029868841617987436,
  height: 0.6768627450980391}
- {id: 5, label: HEAD, length: 0.08102043665187697, volume: 0.12256144604871597, height: 0.7761689291101056}
- {id: 6, label: ARM_A, length: 0.16501951736910592, volume: 0.07880524633528051,
  height: 0.8527903469079938}
- {id: 7, label: LEG_A, length: 0.2606332821287044, volume: 0.25504243359418055, height: 0.226115978306216}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 7]
- [3, 4]
- [3, 7]
- [4, 5]
- [4, 6]
- [5, 6]
