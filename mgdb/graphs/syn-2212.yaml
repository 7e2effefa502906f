id: syn-2212
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: arm_raised_l+squat
  body: {height_scale: 1.0, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: arm_raised_l
  leg_pose: squat
nodes:
- {id: 0, label: LEG_B, length: 0.2190992870280405, volume: 0.26120045950603105, height: 0.22126126126126122}
- {id: 1, label: ARM_B, length: 0.19438322799491037, volume: 0.10712234348075819,
  height: 0.5407407407407407}
- {id: 2, label: LOWBODY, length: 0.0660433100307638, volume: 0.14345203905801263,
  height: 0.48730158730158735}
- {id: 3, label: LEG_A, length: 0.23155462374816485, volume: 0.2712521539345204, height: 0.22631578947368422}
- {id: 4, label: BODY, length: 0.024585878872871118, volume: 0.03711947156806433,
  height: 0.6077777777777778}
- {id: 5, label: HEAD, length: 0.07400531269187095, volume: 0.1083429063756462, height: 0.7263492063492062}
- {id: 6, label: ARM_A, length: 0.19032835963337827, volume: 0.07151062607696726,
  height: 0.8269534050179211}
edges:
- [0, 2]
- [0, 3]
- [1, 2]
- [1, 4]
- [2, 3]
- [2, 4]
- [4, 5]
- [4, 6]
- [5, 6]
