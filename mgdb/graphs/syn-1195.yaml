id: syn-1195
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: lunge_l+walk_l+lunge_l+squat
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: lunge_l
  leg_pose: walk_l
  left_arm_pose: lunge_l
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.17254169142523879, volume: 0.10995227152200815,
  height: 0.8888329979879277}
- {id: 1, label: LEG_B, length: 0.2376379131509217, volume: 0.22370514406929468, height: 0.2746478873239437}
- {id: 2, label: BODY, length: 0.07667181813011409, volume: 0.19029520947498677, height: 0.6488262910798123}
- {id: 3, label: HEAD, length: 0.09087165323838763, volume: 0.13381651051794238, height: 0.8864954432477214}
- {id: 4, label: LEG_A, length: 0.24216693400727546, volume: 0.23404631430086623,
  height: 0.26190476190476186}
- {id: 5, label: ARM_A, length: 0.18010999004806252, volume: 0.1081845501149019, height: 0.8688683827100536}
edges:
- [0, 2]
- [0, 3]
- [0, 5]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [2, 5]
- [3, 5]
