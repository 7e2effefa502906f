id: syn-3743
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+walk_r
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.1694962158948409, volume: 0.1274717514124294, height: 0.7007716049382716}
- {id: 1, label: LEG_B, length: 0.267217028981182, volume: 0.2422904896421846, height: 0.26728395061728394}
- {id: 2, label: BODY, length: 0.081901746583449, volume: 0.17225753295668553, height: 0.6533224400871459}
- {id: 3, label: HEAD_UPARM, length: 0.22499147407201386, volume: 0.22404661016949154,
  height: 0.941358024691358}
- {id: 4, label: LEG_A, length: 0.2563935344685142, volume: 0.23393361581920905, height: 0.2879050925925926}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
