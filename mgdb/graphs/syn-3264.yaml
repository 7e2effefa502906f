id: syn-3264
topology: ARM*2+HEAD_UPARM+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+walk_l
  body: {height_scale: 1.08, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_B, length: 0.21584821136831733, volume: 0.12318994137175955,
  height: 0.5830769230769229}
- {id: 1, label: LEG_B, length: 0.18589246043553478, volume: 0.08370417461326553,
  height: 0.1713527851458886}
- {id: 2, label: LEG_A, length: 0.10633026192792008, volume: 0.18358409267500178,
  height: 0.4095726495726495}
- {id: 3, label: ARM_A, length: 0.08775536547166438, volume: 0.19382637564455746,
  height: 0.607051282051282}
- {id: 4, label: HEAD_UPARM, length: 0.10816187192859798, volume: 0.1582962492053401,
  height: 0.8615384615384615}
- {id: 5, label: LEG_A, length: 0.29601182886796545, volume: 0.25739916649007555,
  height: 0.23947525342874185}
edges:
- [0, 1]
- [0, 2]
- [0, 3]
- [0, 4]
- [1, 2]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
