id: syn-0825
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+walk_l+head_on_shoulder_l+a_pose
  body: {height_scale: 0.95, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: walk_l
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: a_pose
nodes:
- {id: 0, label: ARM_A, length: 0.1889220643243297, volume: 0.11115988148798421, height: 0.743778801843318}
- {id: 1, label: LEG_B, length: 0.24540431845837293, volume: 0.21825962910128388,
  height: 0.28571428571428575}
- {id: 2, label: BODY, length: 0.09099224432808249, volume: 0.22462416328322177, height: 0.6928571428571428}
- {id: 3, label: HEAD_UPARM, length: 0.22187432420936298, volume: 0.21321189509491933,
  height: 0.9527472527472527}
- {id: 4, label: LEG_A, length: 0.252807048679852, volume: 0.23274443103259082, height: 0.27460317460317446}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
