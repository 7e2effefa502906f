id: syn-0211
topology: ARM*2+BODY+HEAD+LEG*2/c2
provenance:
  kind: synthetic
  unit: mix
  name: hands_on_head+kick_r
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_on_head
  leg_pose: kick_r
nodes:
- {id: 0, label: ARM_B, length: 0.1862225687710699, volume: 0.13080037371535347, height: 0.9108952702702703}
- {id: 1, label: LEG_B, length: 0.23206980270957003, volume: 0.24182497664279043,
  height: 0.3974358974358976}
- {id: 2, label: BODY, length: 0.08056208532917289, volume: 0.1929305512301464, height: 0.6697635135135135}
- {id: 3, label: HEAD, length: 0.06667248847669181, volume: 0.07505450015571473, height: 0.8773388773388774}
- {id: 4, label: LEG_A, length: 0.24825048594242544, volume: 0.23933354095297416,
  height: 0.2652761457109282}
- {id: 5, label: ARM_A, length: 0.1862225687710699, volume: 0.12005605730302087, height: 0.9108952702702703}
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
