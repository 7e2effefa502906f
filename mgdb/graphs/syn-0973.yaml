id: syn-0973
topology: ARM*2+BODY+HEAD+LEG*2/c0
provenance:
  kind: synthetic
  unit: mix
  name: walk_l+t_pose
  body: {height_scale: 0.95, thickness_scale: 1.35}
  pitch: 0.02
  pipeline: {cleanup: true, method: saito, prune: true, min_views: 6}
  upper_pose: walk_l
  leg_pose: t_pose
nodes:
- {id: 0, label: ARM_B, length: 0.1297570424147858, volume: 0.11146956447915782, height: 0.7109589041095893}
- {id: 1, label: LEG_B, length: 0.25681482312123166, volume: 0.22242974785635453,
  height: 0.2567004169148302}
- {id: 2, label: BODY, length: 0.0850884361282871, volume: 0.19050853213345786, height: 0.6652397260273972}
- {id: 3, label: HEAD, length: 0.08924364136833308, volume: 0.13379743611512016, height: 0.9024979854955679}
- {id: 4, label: LEG_A, length: 0.2535021248586092, volume: 0.2379658714661686, height: 0.2567004169148302}
- {id: 5, label: ARM_A, length: 0.1855939321087531, volume: 0.10382884794974107, height: 0.6738842244807778}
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
