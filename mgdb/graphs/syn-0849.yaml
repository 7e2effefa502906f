id: syn-0849
topology: ARM*2+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: pose
  name: upper_arm_on_body_l
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  declared_topology: upper_arm_on_body
nodes:
- {id: 0, label: ARM_B, length: 0.18324079046827516, volume: 0.09880630826871131,
  height: 0.7397260273972603}
- {id: 1, label: LEG_B, length: 0.26435904824749484, volume: 0.24893264790450462,
  height: 0.2567004169148302}
- {id: 2, label: LOWBODY, length: 0.07414401682129888, volume: 0.1443757079376143,
  height: 0.644538110291535}
- {id: 3, label: BODY, length: 0.028097495989266752, volume: 0.03886032935436089,
  height: 0.7662100456621004}
- {id: 4, label: HEAD_UPARM, length: 0.0895174795100146, volume: 0.15596410211727801,
  height: 0.903303787268332}
- {id: 5, label: LEG_A, length: 0.26139797240042517, volume: 0.22349045917922797,
  height: 0.2567004169148302}
- {id: 6, label: ARM_A, length: 0.09924319656322464, volume: 0.08957044523830268,
  height: 0.7193123824872414}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 5]
- [2, 3]
- [2, 5]
- [2, 6]
- [3, 4]
- [3, 6]
