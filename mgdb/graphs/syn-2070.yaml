id: syn-2070
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_hips+walk_l+hands_on_hips+squat
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_hips
  leg_pose: walk_l
  left_arm_pose: hands_on_hips
  right_arm_pose: squat
nodes:
- {id: 0, label: ARM_B, length: 0.19204527160386806, volume: 0.09894195024306547,
  height: 0.8992592592592595}
- {id: 1, label: LEG_B, length: 0.2040050481076881, volume: 0.23667905824039653, height: 0.2934472934472933}
- {id: 2, label: BODY, length: 0.07571691434585485, volume: 0.1809169764560099, height: 0.6602777777777776}
- {id: 3, label: HEAD, length: 0.07714238587815168, volume: 0.11752931083786101, height: 0.892549019607843}
- {id: 4, label: LOWBODY, length: 0.013105605504583695, volume: 0.012200934134019636,
  height: 0.5437037037037037}
- {id: 5, label: ARM_A, length: 0.19972872031367367, volume: 0.16499857020303116,
  height: 0.7215238095238096}
- {id: 6, label: LEG_A, length: 0.2382560542461799, volume: 0.18873319988561624, height: 0.24414814814814803}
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
- [4, 5]
- [4, 6]
- [5, 6]
