id: syn-2747
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: t_pose+lunge_l+t_pose+knee_raised_l
  body: {height_scale: 1.08, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: t_pose
  leg_pose: lunge_l
  left_arm_pose: t_pose
  right_arm_pose: knee_raised_l
nodes:
- {id: 0, label: ARM_B, length: 0.17467509840071208, volume: 0.10924911376087657,
  height: 0.7481473408892761}
- {id: 1, label: LEG_B, length: 0.25360710688099597, volume: 0.2442797292942314, height: 0.2652761457109283}
- {id: 2, label: BODY, length: 0.07811594332402012, volume: 0.17853689977441187, height: 0.6429476351351352}
- {id: 3, label: HEAD, length: 0.08618688899523859, volume: 0.11784294768503598, height: 0.884572072072072}
- {id: 4, label: LEG_A, length: 0.2331481296236409, volume: 0.2516919110538189, height: 0.28349626221966656}
- {id: 5, label: ARM_A, length: 0.17426683277539248, volume: 0.09839939843162532,
  height: 0.8311749249249248}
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
