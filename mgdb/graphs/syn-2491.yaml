id: syn-2491
topology: ARM+BODY_LEGS+HEAD_BODY_ARMS+LEG*2+LOWARM/c1
provenance:
  kind: synthetic
  unit: mix
  name: hand_on_belly_l+squat+hand_on_belly_l+walk_l
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hand_on_belly_l
  leg_pose: squat
  left_arm_pose: hand_on_belly_l
  right_arm_pose: walk_l
nodes:
- {id: 0, label: ARM_A, length: 0.21055594241278483, volume: 0.13093545635484788,
  height: 0.5813366960907944}
- {id: 1, label: LEG_B, length: 0.1822741335328409, volume: 0.09112880295706567, height: 0.19672131147540986}
- {id: 2, label: BODY_LEGS, length: 0.1107990170989114, volume: 0.17379869206710266,
  height: 0.43442622950819665}
- {id: 3, label: LOWARM_A, length: 0.0678662377338394, volume: 0.11565254478248507,
  height: 0.5983606557377049}
- {id: 4, label: HEAD_BODY_ARMS, length: 0.1394874983941502, volume: 0.2235570088143304,
  height: 0.844262295081967}
- {id: 5, label: LEG_A, length: 0.28901717082747325, volume: 0.26492749502416835,
  height: 0.27470093043863536}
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
