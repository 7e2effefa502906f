id: syn-3507
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+lunge_l
  body: {height_scale: 1.08, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: lunge_l
nodes:
- {id: 0, label: ARM_A, length: 0.19077712315828815, volume: 0.12555197517603534,
  height: 0.7948933782267115}
- {id: 1, label: LEG_B, length: 0.260239601968307, volume: 0.24424155627163144, height: 0.26728395061728394}
- {id: 2, label: BODY, length: 0.0801679321771156, volume: 0.16923260532283088, height: 0.6533224400871459}
- {id: 3, label: HEAD_UPARM, length: 0.21911661798652385, volume: 0.2255639097744361,
  height: 0.941358024691358}
- {id: 4, label: LEG_A, length: 0.24969872470976526, volume: 0.23540995345506624,
  height: 0.2879050925925926}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
