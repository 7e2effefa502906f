id: syn-3181
topology: ARM*2+BODY+HEAD+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: walk_r+t_pose+walk_r+squat
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_r
  leg_pose: t_pose
  left_arm_pose: walk_r
  right_arm_pose: squat
nodes:
- {id: 0, label: UNLABELED, length: 0.015755883069349587, volume: 0.0005998350453625253,
  height: 0.9638554216867471}
- {id: 1, label: ARM_B, length: 0.16840757352905256, volume: 0.094773937167279, height: 0.8939759036144578}
- {id: 2, label: UNLABELED, length: 0.013321003912034281, volume: 0.00029991752268126266,
  height: 0.9728915662650602}
- {id: 3, label: LEG_B, length: 0.2192672199473261, volume: 0.24825672939941518, height: 0.2673334848829279}
- {id: 4, label: BODY, length: 0.06073377597846856, volume: 0.11269400914748444, height: 0.6995983935742972}
- {id: 5, label: LOWBODY, length: 0.01723435717629351, volume: 0.02684261827997301,
  height: 0.5903614457831325}
- {id: 6, label: HEAD, length: 0.07360462021930018, volume: 0.12184149358926297, height: 0.9082998661311914}
- {id: 7, label: LEG_A, length: 0.2218801671375561, volume: 0.23273599760065983, height: 0.26710616049102065}
- {id: 8, label: ARM_A, length: 0.06625077811120797, volume: 0.08817575166829122,
  height: 0.7757182576459686}
- {id: 9, label: LOWBODY, length: 0.05971998113248542, volume: 0.05855889630351654,
  height: 0.6726907630522088}
- {id: 10, label: LOWARM_A, length: 0.08382463978692593, volume: 0.01522081427607408,
  height: 0.6279234585400426}
edges:
- [0, 1]
- [0, 2]
- [1, 2]
- [1, 4]
- [1, 6]
- [1, 8]
- [3, 5]
- [3, 7]
- [4, 5]
- [4, 6]
- [4, 8]
- [4, 9]
- [5, 7]
- [5, 9]
- [6, 8]
- [8, 9]
- [8, 10]
- [9, 10]
