id: syn-0271
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+walk_r+walk_l+rest
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: walk_r
  left_arm_pose: walk_l
  right_arm_pose: rest
nodes:
- {id: 0, label: ARM_B, length: 0.1847285917565206, volume: 0.1013639181649101, height: 0.7316468253968255}
- {id: 1, label: BODY, length: 0.09655037472115313, volume: 0.23512089274643522, height: 0.6604938271604938}
- {id: 2, label: LEG_B, length: 0.25444246093279493, volume: 0.2532548047117173, height: 0.25966183574879215}
- {id: 3, label: HEAD, length: 0.07695392482542027, volume: 0.10399876007439554, height: 0.901851851851852}
- {id: 4, label: ARM_A, length: 0.15055100493823204, volume: 0.09252944823310601,
  height: 0.7045940170940171}
- {id: 5, label: LEG_A, length: 0.23677364282587895, volume: 0.21373217606943584,
  height: 0.27083333333333337}
edges:
- [0, 1]
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 4]
- [1, 5]
- [2, 5]
- [3, 4]
