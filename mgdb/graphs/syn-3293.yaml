id: syn-3293
topology: ARM+BODY+HEAD_UPARM+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: head_on_shoulder_l+kick_r+head_on_shoulder_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: head_on_shoulder_l
  leg_pose: kick_r
  left_arm_pose: head_on_shoulder_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: LEG_B, length: 0.22183015455938562, volume: 0.2245375447832127, height: 0.4175925925925926}
- {id: 1, label: ARM_A, length: 0.17221319600915913, volume: 0.1131827155077868, height: 0.7209611044736494}
- {id: 2, label: BODY, length: 0.08541767543042564, volume: 0.19675367405132704, height: 0.7039202945635694}
- {id: 3, label: LEG_A, length: 0.26929029510211844, volume: 0.2554653798347591, height: 0.2800640146319158}
- {id: 4, label: HEAD_UPARM, length: 0.2512486788989111, volume: 0.2100606858229144,
  height: 0.9562209964101219}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
