id: syn-3222
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+kick_r+lunge_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: kick_r
  left_arm_pose: lunge_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.20840168582730942, volume: 0.22863602110022613,
  height: 0.4044897538873442}
- {id: 1, label: ARM_B, length: 0.1561097884431896, volume: 0.09886963074604373, height: 0.6999999999999998}
- {id: 2, label: BODY, length: 0.07129388805077921, volume: 0.17739261492087416, height: 0.6862745098039216}
- {id: 3, label: UNLABELED, length: 0.016475205492102983, volume: 0.008364732479276564,
  height: 0.7951807228915664}
- {id: 4, label: HEAD, length: 0.07800606073450171, volume: 0.12268274302938963, height: 0.9036144578313253}
- {id: 5, label: LEG_A, length: 0.25686134837234625, volume: 0.2709871891484552, height: 0.27338985571917296}
- {id: 6, label: ARM_A, length: 0.15957168965564664, volume: 0.08944988696307461,
  height: 0.874854255732608}
- {id: 7, label: UNLABELED, length: 0.01971972198076849, volume: 0.0010550113036925397,
  height: 0.9156626506024097}
- {id: 8, label: UNLABELED, length: 0.03356061144335554, volume: 0.0025621703089675966,
  height: 0.9173838209982789}
edges:
- [0, 2]
- [0, 5]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
- [6, 7]
- [6, 8]
- [7, 8]
