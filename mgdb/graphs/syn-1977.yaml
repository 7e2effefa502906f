id: syn-1977
topology: ARM*2+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: knee_raised_r+kick_r+knee_raised_r+hands_on_head
  body: {height_scale: 1.0, thickness_scale: 1.2}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: knee_raised_r
  leg_pose: kick_r
  left_arm_pose: knee_raised_r
  right_arm_pose: hands_on_head
nodes:
- {id: 0, label: ARM_B, length: 0.18685952259426417, volume: 0.14497607655502392,
  height: 0.9099032017870438}
- {id: 1, label: LEG_B, length: 0.22974302344166353, volume: 0.23741626794258372,
  height: 0.3903958207755675}
- {id: 2, label: HEAD, length: 0.04233084784416025, volume: 0.019904306220095692,
  height: 0.9353023909985936}
- {id: 3, label: BODY, length: 0.08288504237447708, volume: 0.1894736842105263, height: 0.6648206751054851}
- {id: 4, label: HEAD, length: 0.07118034355142369, volume: 0.06267942583732057, height: 0.8725738396624471}
- {id: 5, label: LEG_A, length: 0.24577559107431196, volume: 0.24698564593301434,
  height: 0.2509704641350211}
- {id: 6, label: ARM_A, length: 0.14122562911969935, volume: 0.0985645933014354, height: 0.8069620253164556}
edges:
- [0, 2]
- [0, 3]
- [0, 4]
- [0, 6]
- [1, 3]
- [1, 5]
- [2, 4]
- [3, 4]
- [3, 5]
- [3, 6]
- [4, 6]
