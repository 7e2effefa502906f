id: syn-0204
topology: ARM_C+BODY+HEAD+LEG*2/c1
provenance:
  kind: synthetic
  unit: mix
  name: hands_clasped+squat
  body: {height_scale: 0.95, thickness_scale: 1.0}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: hands_clasped
  leg_pose: squat
nodes:
- {id: 0, label: ARM_C, length: 0.32044545972328503, volume: 0.18783490224475016,
  height: 0.7358101135190921}
- {id: 1, label: LEG_B, length: 0.2390682522614582, volume: 0.25170166545981176, height: 0.24988753936122354}
- {id: 2, label: LOWBODY, length: 0.05858177010482687, volume: 0.06763215061549602,
  height: 0.5366826156299841}
- {id: 3, label: BODY, length: 0.06792974978362987, volume: 0.13048515568428673, height: 0.6058897243107769}
- {id: 4, label: HEAD, length: 0.0820605548729356, volume: 0.12353367125271542, height: 0.8760233918128657}
- {id: 5, label: LEG_A, length: 0.23191421325386444, volume: 0.23881245474293988,
  height: 0.24988753936122354}
edges:
- [0, 3]
- [0, 4]
- [1, 2]
- [1, 3]
- [1, 5]
- [2, 3]
- [2, 5]
- [3, 4]
- [3, 5]
