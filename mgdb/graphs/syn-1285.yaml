id: syn-1285
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l+head_on_shoulder_l+walk_r
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_r
nodes:
- {id: 0, label: ARM_A, length: 0.18175852079576815, volume: 0.11729297446040071,
  height: 0.6640198511166252}
- {id: 1, label: BODY, length: 0.0822867655757959, volume: 0.19434173187720352, height: 0.6692307692307692}
- {id: 2, label: LEG_B, length: 0.2705141069794044, volume: 0.25006449393756985, height: 0.27542213883677297}
- {id: 3, label: HEAD_UPARM, length: 0.21315947384234366, volume: 0.22246108865766617,
  height: 0.9426195426195427}
- {id: 4, label: LEG_A, length: 0.25228113280668785, volume: 0.21583971106715968,
  height: 0.29005628517823634}
edges:
- [0, 1]
- [0, 3]
- [1, 2]
- [1, 3]
- [1, 4]
- [2, 4]
