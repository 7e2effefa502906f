id: syn-3740
topology: ARM+BODY+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+knee_raised_r+head_on_shoulder_l+arms_forward
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: knee_raised_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: arms_forward
nodes:
- {id: 0, label: UNLABELED, length: 0.04639177466316879, volume: 0.0017032666220573027,
  height: 0.84891240446796}
- {id: 1, label: ARM_A, length: 0.16383117529362523, volume: 0.11205061135105542,
  height: 0.8609825102880657}
- {id: 2, label: LEG_B, length: 0.2138920215695758, volume: 0.22112050611351056, height: 0.46884185773074666}
- {id: 3, label: BODY, length: 0.07822644405532866, volume: 0.15968124581787216, height: 0.691358024691358}
- {id: 4, label: HEAD_UPARM, length: 0.2384356369109457, volume: 0.23480747004075675,
  height: 0.9388203017832648}
- {id: 5, label: LEG_A, length: 0.25922294750735586, volume: 0.2706369000547479, height: 0.27920227920227914}
edges:
- [0, 1]
- [1, 3]
- [1, 4]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
